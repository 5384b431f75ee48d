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

rng: 15584179537950310761 10274212833823230935 17718073598725558650 5973502584278276571 10570305600011189417 10939279278779853019 474781366209774921 13033248787263633157 10001665721311123253 765570893740926571 13512046754162363012 13280414218365295467 12789856218811758618 4674208374485155227 7810947039288886215 14040038453559697373 17975677911351063595 13547699252593828276 8655884994255712756 1465591620645178969 8692353355715867279 12210480527495552411 18044754640900388227 16567546128784463246 10632894884942459366 11915470566780410741 16589280565133037930 1208471861793464759 10617435136557747770 17449127021441111748 4865106577366374949 8956943058001068036 10339944950660307829 11603881053077473675 2554873784837928431 6411695306851487323 51957608067347902 7261763370602309482 13636033718869994096 2524059243445424065 6539911461769500394 6376642041449464646 17901247189405401222 4625332663478647240 6657376212372906230 5672717023847473344 5887866254894551908 12767890436144171713 5465293021069627933 13572601690532103118 16269929189072215057 2256029757623563848 1780419424486216548 6957815133220009465 3365461980332401635 13237024274799888585 1185822233303755494 15181260844990755015 9359236702574036649 2400458222216091339 6157792833590870643 9371450723093605920 14800281881876326860 14203171431173559883 4523337670526167479 12370341159834149775 3883420190107299054 15595837472387068033 9450008796607506411 6369291382004378207 4544398470774160864 3280851490648214675 17131051300094276867 7021610221390233331 9855322035688685416 17824067993605473807 14597261738999771279 24167470928846656 16998915076187866712 8069651809726230027 15177003836816264391 17180578676965060428 8190916745819503654 17881705198687337618 8848767247189113422 14744855207733616226 14951534624395136492 11965188422725698075 1479478092389232964 9673148544783283018 11706553255698447073 14604767370989871023 14268615157886261998 8553890381175568197 13814255557340243721 14695674696885166104 8151826446092474118 3794406946088147660 17441305546670983356 18321222549282462405 1700751203174405491 15948246184819238026 7495691535895950001 16109640005330032335 10997007911177341803 16365404593379282884 18185964813116473497 380482999135532861 17767127216370658183 7253602170568286243 14355814678620014910 6561370409458716761 5416203281636419658 10003739828363858932 723318060269711327 796176088264691970 11468108914507532699 10127568744813092422 16903299806203967974 7621474782989466674 16387386913499248760 4888944247062085082 4196030322611003668 3131163038105698881 10097846965113351000 16613607672434389703 7112857601767495567 3412231801419822878 14007862422645974284 6943334192580265339 11422604793681213571 1284247157603044132 11313983379413144805 527696030193216703 10938339752777599609 8854443676549097614 669382755907512920 2513854677590611135 7845751280752767499 17371089067086785146 12539955986304665422 13092045132202760892 9291584349343487785 1212407530234444606 16580544123955070785 18351944741536056083 14801081641396060991 16315355899562473341 11000552089308496135 4943605340619522066 10562089474996554198 17302811835726296309 10570384351971635489 4638141501132411259 997911929859562076 569677183676030762 6256649447630714708 17336603789994592961 11026442982605827005 13665287391057816458 2936103791035654200 4210781025775990637 5334098335203698951 1694989139508775255 5364011774924158183 13650416583887443381 1019909284627640942 2867311110871370196 17084527854697999226 11957178660419329495 16159114250051188350 13928708057068756734 15885400257189420811 17172688701423505097 9296661168648964222 4361845567353687183 5122325598565597900 5328391102393486784 17872381173784862724 14759833487876155828 9351797273894457847 14678113988032905457 2708632400698222097 14710862060816058605 4847930351093870855 11453491771902972262 5820672610085086284 17852028962982319923 5633190514930469436 9133597100219221517 10591628330831285651 4889236845409193970 1935194842629812447 14877011411898806762 14124331580761544746 15676666409085613351 5469003866209394781 6794208063080489554 9236537178987478965 9299072078366615188 7120972806693107816 3240284025472850512 16276382005228102398 3458014741008352374 9979398537096303592 15187492345797549644 14472321385480420028 3478309617284573340 426677997167408289 10378504499769780596 15485050549479411323 4472706583910944976 14355593432569312008 12613917110045085982 12289743978265654430 16902120165544379626 13891634984742017679 3490415236461718509 14589957282137867414 11583687756518021260 7008731547661049973 2109276614788957117 15511175789087447229 17447592764088547112 2682669739256265896 13662877147649446972 4886076024788007423 12932711207933052505 13785498928555522631 14738834778359174804 2986188091350472297 10154678244273407660 14236867756549750782 5455172825896562410 14300300764086806554 15580395912604210667 8918285437934612671 1704142617772642664 491842502692637563 10483413654864493556 15560833227339294515 13282785557018147731 4643404108810172832 703928351489976876 11700403076032273512 13316435725494335753 5524143108930364100 17824163796602321412 16304868219893515772 8787520237863960437 9510873684273771537 9738124761159712192 2664932445253339312 3774720478480365550 3943471820364085038 16241259179460084646 16719855845850994790 9022063782817079435 1113623825546698112 2570080635289151274 5160918766850106847 7974041334869238593 3355139891382312023 12285904314660261221 10838894451527466405 6982263916221062502 8340957053860735922 3374840692549760825 6738968221444217899 15910314089326381560 17654458155501858607 7165874023753664076 2332633095671348250 17605594733775808519 322622371958737259 2646868998569135694 3022544182474422401 3477157448921464505 8594182353168888961 1520118256174148523 16080310854200037706 8193951942934095549 15295761241288125699 155502429782391047 16767986964950598778 12916515338800816211 11207801429708026528 16949970802174315049 2332690231229263526 15673610779632589037 14988809979635567112 164943272725248717 9123215879697108773 4163583759706205649 7630274792783699369 18442534598212949838 18083991805745913916 12117179431192611496 7181010015034336864 7756890529125032361 9932253623241976381 17927115927095865368 6225424611691671765 2698705820284916659 1807040784109095937 18186288296613873498 14210622054901369823 1850174714059768792 776471993602501547 8512418317083284184 11881305864831360472 17453903684482745975 237
next_genome_id: 10100
next_species_id: 155
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 6, 21], [10, 5, 23], [11, 8, 25], [12, 6, 27], [13, 7, 29]]
  splits: [[0, 6, 9], [0, 7, 13], [1, 6, 12], [3, 8, 11], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29415206303637387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2450809857767595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7705601885791645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3154320734366935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6392557599418287, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3842359637703088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7877920805501104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0244408589855154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5267442253638309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.610006010381777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1282199452609145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3866905077294705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6380455629529056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6447250317764386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6259115179156642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05651265143767359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.791179103973586, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5011090128885074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.077006797284917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3699766468660519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.859273480080873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9926051821334037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45774281647310344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0315786868448096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.551148438675416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2800598068941955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9747667322943987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29415206303637387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4057905246051563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3699766468660519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9926051821334037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15562457776127986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7287208225496435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3154320734366935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29415206303637387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0013430140269817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2450809857767595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9995479901069761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7136991318505644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.690404045656832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5331429826330232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3414189574549907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5500352421655643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6392557599418287, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1922501370763205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5694910251631355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9701744324385859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4596232135893707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9926051821334037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3625691358606887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30850599414194524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0456813931032887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.398613634594432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05651265143767359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1922501370763205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.296115089859806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9701744324385859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5842878149947475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.610006010381777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5794757605187537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9781581419945513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3866905077294705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6380455629529056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1353266345693385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9059601122998813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1720622514490848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05651265143767359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.791179103973586, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41512608592970257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2288438499648662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9701744324385859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.119325431192367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1282199452609145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3866905077294705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6380455629529056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.054580441184433504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4312056825194721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05651265143767359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8323390485437703, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8627333020813721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5853439403465766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2415693578392557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3408297810492886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8158154239795224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48060504725800146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04594847242449929, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02550912665896693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7328839637951775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8981138297024747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.318812446474223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8130904607635432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5681839451721348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1140634856104763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1466428354326168, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.575492556145426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9041044691570033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32395881938309995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2723326985630405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42288524822623313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03543162139349976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2458571749422274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26648889374906193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8773819616137399, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4500478647081125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8627333020813721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5853439403465766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0706820969164716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5289750431739324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2521597131329103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0344822886533187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18830136318852508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558354715858121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8819795966185753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062402684432094846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6945476453337838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155497229271737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2220635336400352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2480150888992938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16165169458676898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5452377043386012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9036883707597922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.041234015234683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4072542871748932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16010593005789664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6906029355221828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21518055834758543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8124047498023526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5263631565077516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4999948651662094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3315091000285061, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9134844688913494, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.691633961809747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1639503533145616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5687910842721733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6537000878277789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5448721415058219, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6302952118269661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29715121966764385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.853141865994905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.007187451404865763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558354715858121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8819795966185753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9206806842621522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062402684432094846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30668832494914694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6945476453337838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155497229271737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2220635336400352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4150419804024605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16165169458676898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5452377043386012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2560318357260417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0208468434390221, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9036883707597922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9493520879637415, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.518118565623864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7163437581800691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04925579507089384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7287407739602334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5809376481525375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1045164168259771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0798253164706435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9980048306731697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34582475735981566, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.815721482484979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7432287636111786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155497229271737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2220635336400352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.446898247403995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25661478457593195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7815788970375719, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42038091622290236, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1748316609862477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9134844688913494, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1500932686556848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03693153055722331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4028853706749048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9336869697925367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9098206783772755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5270630308197222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7862886848080322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9134844688913494, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6636783155565951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062402684432094846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21518055834758543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2220635336400352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7409044867313432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5263631565077516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1610321266478891, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5452377043386012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9980048306731697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9616447097489478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1500932686556848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6665588036841705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2621375436471807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16165169458676898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7815788970375719, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24458313564057194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9036883707597922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7116800349541088, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5141962607413118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2928139444586677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3488476920274745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8648329759484352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.034314851093427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23026728036324073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7641908674943303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5417232630629165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.751611754483419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23026728036324073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41208125642224747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.272077306455898, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6658961655511378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.912301167621899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7780218389512832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8862991472566648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4298518666816071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4136395991987356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.025199706101769248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7190320965215835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6658961655511378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.246576352839356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4297568424685696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1882091934968226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.751611754483419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.192845735502144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6622647725514255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7034245163407583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6658961655511378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19874958465458964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2596672526911883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.036940984242901154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9768694224588517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.500421808251641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5510613438232198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43472969630163016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.550123184887947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.015176142523385505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.003475976535429859, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8742855192432043, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7101440203245521, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3733405671199336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07597522997657247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6208974367743573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4406813610889007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3313458231137174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3152930038596369, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4251169943384502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33213587801732136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6141669423923319, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5898533746987564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.062390627036329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9358273658240688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.751611754483419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0851637771838632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25979487687026304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7148692228643998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06935842588812419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.858160831093925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3862443557901054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.709548039429857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3702040900569329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.911729655651527, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.689358402802562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7148692228643998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1625738498334699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06935842588812419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3862443557901054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9415547963001578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6254542404319317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08237273774319162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022926412333948765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10953437292971246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.065951177424921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.911729655651527, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8329260155502638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4881969682399103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2268627672797905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06133750088491352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5199622714296535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1683065889188975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3804761456073018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8900498503831451, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2735564296524569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6004936813736494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0770310749341416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.471773265569307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6064674044374676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.855746199744725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.931777691577384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6157714655482254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28306475563602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8900498503831451, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.328675379562204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7148692228643998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.78666221826365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06935842588812419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896952578620557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3862443557901054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.709548039429857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3702040900569329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2088118749902108, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5988950628125749, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.934516364026327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3509371603374043, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8752621179454707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9942600662036076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.471773265569307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3790823993648347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.398212260579962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4619091326881475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.602339507720099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.064726664043231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6157714655482254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6689345864460021, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9903458290899183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3401779532425673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08408846946436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8900498503831451, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.858160831093925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5127564834787262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5199622714296535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.911729655651527, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.034350655875361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24234303958005554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4265161495286782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9527103513377928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0162534227108986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41632360135883306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5199622714296535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9903458290899183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23057720341217058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1683065889188975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08408846946436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.249191361707469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9138609543848428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.693489640771754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8401146145201364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.414862897734191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5763221290219682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3702957394236098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.433672695068355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9318953590987908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09180497516180738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.232307904096324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.958956441970067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9935310222757525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9042551113190976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5132644042456755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6113775962239547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6560196518381396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3867055738042855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9940523045648193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7147717745849733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3702957394236098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.464028058343165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9652717447983054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5672805796798189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.232307904096324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5443777687760911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9935310222757525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6839718081457629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.429907245422264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6113775962239547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3059674171453914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8554483379216573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1952113170872668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.363231997725029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4609978777966347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09180497516180738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5575295960760578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.416211122210671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8895651094507642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.161888916482894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35438810278705146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3867055738042855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.200387291761105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11648026156241703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7147717745849733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281134687057732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.080249848138091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0032773085528498003, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.327432791859703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.950342835017646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12595367554000653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1476304913152737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3666464440676798, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37550518632037033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6214029152236435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.231363376836572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.199700440334473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6570114619058718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4571163922366237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.084623536775143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1780238093235507, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.760215273320851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5793422994457569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6196646624611133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19295830845728235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1542762821111905, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8396141898922744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27833189350118515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4042962766992818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1542762821111905, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5143729674855321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6430096850528988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.01060490084909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.175482159183963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1542762821111905, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7083847255083333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2407268426258794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0160219920383442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.278786698849086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6853806359651458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1542762821111905, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3698476521178006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2635044267343652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.743014742081485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.585876290765718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.906638024784764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1559724420466092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5082405948083295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35222936189077036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1542762821111905, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5565865770176963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11731663796532471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1105753641865332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6946550570434258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8513175055294273, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0519014016629407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21863585897476126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03824085058994023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.680190669859642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2148972424463647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8119302373417716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2277687197535805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9355647617718169, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0568847602785647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44016406371846845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28157378817424406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2947381015728197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2890946964271701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8338185890786658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.371340866473855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.654784426088367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4133038703280353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9273557121189524, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1538708193922167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8788957669354778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3414358718114473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5113315179352801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7058173191051336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1552949983271823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9227413922940824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.073973431595922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4736012310103082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8984087206127063, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.280336648392267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15759097243741532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070149851663701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5487098088450626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363526807221861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7511450897782423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0735161038986574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42644685968277296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5663852642858468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7314505785780888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18008799976774292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7999807841813906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8462723169159485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017345918989199904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1870558388889023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.503822707290253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6792105119320684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1621171187213741, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9740123117477173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.403564592347504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08805241892280408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6972068651743237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3706682221014912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.724495424041049, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5879953806953693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427732690790034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508453326347572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9497665902486337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.851723763515512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18560213640512135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8016278412381572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10244640205467137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.589409108428415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0068015605226237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22843394499164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3660938970789053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9600357702086426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3483859659990687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.020269009855126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7847650248602009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3844848648026307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3692504191741572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7076880755698172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9542845725187441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1041007819975877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2982439464772622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.017097749057806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.341079836856403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6533614566279924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.244093803918863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05304443876693837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.447199889720119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.450152294268746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.17220029519823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.591047467689174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.31121608339943657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.5530421291961165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3394502578079357, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7076953656531884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2405982225491063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32852828032637493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6542668569139869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12057224887579705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1193360024478234, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0286464985126772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3790995214677342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.0932465228375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5708799922472764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5215770564473107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7193265920451867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.399441114023052, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.031708875030843, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5445233353541563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.940255171923053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.382895680037824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8737269100880499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08404872079018699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727479835952654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6301841560592083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2922188553422895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9433954063650158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4981424762207045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3517152729988844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6398922374848857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5538252555281691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30014714361262396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6353574211537769, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7676163099341489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4009409779837856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.631265142371903, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19469907825690935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.81163730066702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32124751075217284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1456470658459441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8863028540367615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06760952600009229, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5966999249127287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.646530838944052, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.430926112481958, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.321400480358667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.164321265471767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43605964556574517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5999407540247235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6681905069165053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3300098266578075, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.589360347625244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4797819981074705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7453539760380399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.064127794567026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0986458414443381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1700639936698871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6771259929771936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5866096135563397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1601156568323365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6513834212051786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.89959499404047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6165669240284593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6399575415807889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.900346186911201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2530153592145443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.050410681413342484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.229431921246827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07793864965669742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38805004134550164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09722715516616587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7554832038096024, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03936010774846921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2314829827031406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3729192057265578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01762471887683348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.433640554274073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28947192291207235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11427043993801934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47142590855932537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4836450030116226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5186557201658553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2069878058278625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4867872912684734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.546539426157112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4197903773602537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17419945836577405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24439520623408773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9841030986452597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055956405881914584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7500154796981944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40185861035643194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05325777483594912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4843219066191946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.027554263830851, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9302080289881679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.212617975841685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1816348654583817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4310860940499348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4128353251393246, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9948202269158595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08514638954860165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42840517966053226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7563546368527763, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.301275961621112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.803759715903386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10700968887297369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47718475038324604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9048797619766669, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8739581401196936, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6300271993648558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8404428969771224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.669754388418492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3026328331437331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7594475985367608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6098471574593752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8998082918384265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3583130791041654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.392925977033893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8145873944141808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.564401156170715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.140101143927535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.809179714876014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21551813841845732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5807224321875903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4318950880310206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8913665092139709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.92362062628021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4435053352788265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5074425442674984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7007406572531932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885786200737725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0692931053533612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.334134709263946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.717346514832214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49369141191836485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2542752867939897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2058709361219342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38205716700471004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6326845266253927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.665141549200318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.056667377698917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1928048885870668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.493793391255198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3082951125955373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5509625812710248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9885993485374365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.821316585141449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.234886629720496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2232685194810136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.357627126197428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0780358946684339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8335043559039066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0038311728847360005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7649076709629896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7741162244677626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6908257744599265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3297204169193084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9266898887067745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5037274909067846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0853906204655007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4511945066807463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7104821289359544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3074320570313231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8888679487147977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15349853644040423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21673202891096782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3279797752334769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4867284467099027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2842876077693757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7190313265569361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8149903546635582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.122842553394382, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5081445722774052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9997887385228301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32453923386375155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0563215490210576, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4941854374352317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.526437942598886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5478558901241217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7965832889645348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5967939702240537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1096661327296361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7491564493773732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13866918083344926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5307187528514588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.33893686926406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1811509363714747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8008579979565988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.0597213691103855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16844544155222463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.21785594679649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6891409053471707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1353704069580284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31446859058532994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.208883930679595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.166777784857373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1000621088932856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9518470781770186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.800753468922101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2164791554791448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007641233159086269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04054342575128711, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987817145103268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 12
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10050, 10062, 10064, 10067, 10072, 10073, 10075, 10077, 10081, 10083, 10085, 10086, 10089, 10090, 10091, 10092, 10093, 10094, 10096, 10098, 10099]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5011090128885074, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.077006797284917, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3699766468660519, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.859273480080873, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9926051821334037, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15562457776127986, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.0315786868448096, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6921966867389648, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8688954338731719, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 117
    best_fitness: 8.750622197702729
    last_improved: 89
    created: 77
    members: [10008, 10009, 10010, 10011]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.5985838369236576, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8725673058887127, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8331788710271856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4847209743587551, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8627333020813721, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.442980101009959, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2116596486096727, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 86
    created: 79
    members: [10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.927031577068403, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5332739630131884, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6666547415017141, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.19152878732899947, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5898260028254168, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.13742512113593353, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5156448492621806, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.098926801705898, enabled: true}
  - id: 133
    best_fitness: 8.183502628226844
    last_improved: 93
    created: 86
    members: [10021, 10022, 10023, 10024, 10025, 10026, 10027, 10029, 10030]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7908800732720593, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.29179090441747524, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.516351948003831, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04540781841600822, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9267222139739321, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.3719021408082326, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1983974190379159, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5325798941132676, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6310930240673782, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.206893079521066, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.101009259703558, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1973305397862044, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.20788593353190365, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8208165859161525, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7301272575758988, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.321254083930463, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 137
    best_fitness: 10
    last_improved: 99
    created: 87
    members: [10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4065894070286884, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4872002462948746, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.035868334398010404, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.392139936661342, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.6874244699643413, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8214759735960357, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0226685880983006, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 144
    best_fitness: 8.000000000243393
    last_improved: 98
    created: 96
    members: [10039, 10040, 10041, 10042]
    representative:
      id: 9993
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.113366174438214, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0918883937722853, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.10927838866620279, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5394470666102773, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7033978360596145, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.822443306579852, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.9427723617570556, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3217540700025978, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9100315160241659, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.453814153167081, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9579887837696086, enabled: true}
  - id: 145
    best_fitness: 3.797524057018048
    last_improved: 96
    created: 96
    members: [10043, 10044, 10045, 10046, 10047, 10048, 10049, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10063, 10065, 10066, 10068, 10069, 10070, 10071, 10074, 10078, 10079, 10080, 10084, 10087, 10088, 10095, 10097]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.007156814382959, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.15186016035625233, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.039300317005399085, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5989135733368776, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2686950672756452, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2360206940524483, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.02725059542774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2990270630232241, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5628619023627447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6485394048487274, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.610056428131579, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8936415981378973, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5084627642718267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.12046920047011966, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.019519000128203, enabled: true}
  - id: 150
    best_fitness: 5.835649633602394
    last_improved: 99
    created: 98
    members: [10007, 10076, 10082]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2187182470414546, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5699295551573959, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8985617184920693, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6291868414460047, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2450809857767595, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5657033457085927, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8549772877719224, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8936415981378973, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.16402727739472922, enabled: true}
  - id: 154
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10028]
    representative:
      id: 10028
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7101440203245521, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3733405671199336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07597522997657247, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6208974367743573, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4406813610889007, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3313458231137174, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3152930038596369, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4251169943384502, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1188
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6883974293181728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8982076967608954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5662788678303416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5450675824445963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2238579050840493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7808299000116697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6404705475018413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.981862106646253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09034634248769173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12249548693290457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8241356285548884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7675347791137468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.664647317668392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8741201403244324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9600464600308978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19572952406499278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3540035986894021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.495382113235287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3435011837635142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.085022069747569, enabled: true}
history:
  - [0, 1.23464494001105, 0.015023088965188829, 0.12512089879641397, 0, 48, 3, 6, 20, 0]
  - [1, 3.4703352865209487, 0.06904492807294942, 0.3744083418702207, 0, 142, 5, 6, 20, 0]
  - [2, 3.4703352865209487, 0.06556317642472238, 0.39303202880920957, 0, 200, 2, 6, 20, 0]
  - [3, 3.4703352865209487, 0.10249901660483862, 0.4498611755886516, 0, 300, 4, 6, 20, 0]
  - [4, 8.576530230224156, 0.31969768349389693, 1.4109522230990645, 0, 453, 4, 6, 20, 0]
  - [5, 9.190394367225752, 0.3072696527859216, 1.332061339383055, 0, 564, 3, 6, 20, 0]
  - [6, 9.190394367225752, 0.2204050037041329, 1.0422665213937394, 0, 600, 4, 6, 20, 0]
  - [7, 9.190394367225752, 0.2232425764408513, 1.0702995571551104, 0, 700, 4, 6, 20, 0]
  - [8, 9.190394367225752, 0.3073932646886611, 1.108962047571005, 0, 800, 2, 6, 20, 0]
  - [9, 9.190394367225752, 0.37227277252100494, 1.2525279295820564, 0, 900, 5, 6, 20, 0]
  - [10, 9.190394367225752, 0.7550591526514251, 1.6214624681489598, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 1.033650278853139, 2.223492155274114, 0, 1188, 4, 6, 20, 0]
  - [12, 10, 1.046823779417706, 2.3404752028132707, 0, 1215, 3, 6, 20, 0]
  - [13, 10, 0.9294293583737128, 2.309416545716326, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 1.2788149835595697, 2.5482831029098376, 0, 1400, 4, 6, 20, 0]
  - [15, 10, 0.7026834044753707, 2.13148464424434, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 0.7845909140133613, 2.3078235158694373, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.8176498718816076, 2.1388333080932322, 0, 1700, 6, 6, 20, 0]
  - [18, 10, 1.1413665353363347, 2.6925201319686916, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 0.7981001355771309, 2.3248951055037383, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 0.9015394182610195, 2.556735116711227, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 0.8975359704068664, 2.385101106122034, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.2254794251910877, 2.4872297136799295, 0, 2200, 4, 6, 20, 0]
  - [23, 10, 0.9833395358226963, 2.3440426558888596, 0, 2300, 4, 6, 20, 0]
  - [24, 10, 1.073973514595905, 2.2704127967020553, 0, 2400, 4, 6, 20, 0]
  - [25, 10, 1.0312878319095005, 2.359137397276168, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.1195136125009497, 2.7144146091967754, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 1.265525476263445, 2.9168507810832143, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 0.9820277260171069, 2.6490483272378507, 0, 2815, 8, 6, 20.01, 0.01]
  - [29, 10, 1.5196601994393557, 2.9348015608793654, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.1936957328978661, 2.7931301287190915, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 0.8637211088716019, 2.47472223365072, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 0.8976419619175418, 2.423174170266557, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 0.6501265384488483, 2.0774078036656376, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 0.6912711989040724, 2.2827715315508303, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 0.8551356937498152, 2.492747565396336, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.0391297890195876, 2.650878210207803, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.9471907576535707, 2.5895707787240565, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.3983233535404351, 2.9475398192869773, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 0.6834985420839236, 1.9603290472581874, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 0.645442346640905, 2.110848631555133, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 0.967978073546569, 2.52236142330014, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 0.9372941368014253, 2.4236620826861133, 0, 4200, 5, 6, 20, 0]
  - [43, 10, 0.784977644046923, 2.281335148755271, 0, 4300, 3, 6, 20, 0]
  - [44, 10, 0.7412735874671934, 2.043579964440635, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.0039164105431895, 2.2908444297054036, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 0.8200247202397278, 2.148144248330466, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 0.7836895323451906, 2.1229483012054056, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.0474649018178013, 2.313567990198543, 0, 4800, 3, 6, 20, 0]
  - [49, 10, 1.057755953978891, 2.320058436313775, 0, 4900, 3, 6, 20, 0]
  - [50, 10, 1.2939427027935397, 2.6335403082979063, 0, 5000, 4, 6, 20, 0]
  - [51, 10, 0.5861833810493198, 1.9530980674346345, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 0.7369543807186696, 2.058929083689343, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.5276029454571171, 1.759787698750894, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 0.9570166099343647, 2.2253864655615856, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 0.9202866666847563, 2.15202830249587, 0, 5500, 5, 6, 20, 0]
  - [56, 10, 1.7007460618136343, 2.78507332508071, 0, 5600, 3, 6, 20, 0]
  - [57, 10, 0.5993958645928086, 1.9961764715527341, 0, 5700, 5, 6, 20, 0]
  - [58, 10, 1.1979259135410356, 2.543877786496613, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 0.8590334811168535, 2.1108265540903006, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.8152115757236515, 2.2567982521390513, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 0.8510736056166813, 2.284186048411557, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 0.8916034186383368, 2.0848409153475975, 0, 6200, 5, 6, 20, 0]
  - [63, 10, 0.5258337284920982, 1.551274839824972, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 0.447137295949283, 1.6049760253752992, 0, 6400, 3, 6, 20, 0]
  - [65, 10, 0.48010940415609604, 1.5523703624363563, 0, 6500, 5, 6, 20.01, 0.01]
  - [66, 10, 0.8697709805191545, 1.9316711448773933, 0, 6600, 2, 6, 20, 0]
  - [67, 10, 0.9604088092149397, 2.0858309448207764, 0, 6700, 3, 6, 20, 0]
  - [68, 10, 1.0097040961731814, 2.304621753601762, 0, 6800, 4, 6, 20, 0]
  - [69, 10, 0.8159413856982843, 2.199117796898515, 0, 6900, 3, 6, 20, 0]
  - [70, 10, 0.7041286432211642, 1.8954204746802934, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 0.7155996724411336, 2.252596254866926, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 0.5346238196179481, 1.8592399832049074, 0, 7200, 3, 6, 20, 0]
  - [73, 10, 0.7610611232093926, 2.4153348845002927, 0, 7300, 4, 6, 20, 0]
  - [74, 10, 1.3387251352991407, 2.7864796457005276, 0, 7413, 6, 6, 20, 0]
  - [75, 10, 0.8727857234320324, 2.3268850396749654, 0, 7500, 4, 6, 20, 0]
  - [76, 10, 0.7575995128503145, 1.6887685215562944, 0, 7600, 3, 6, 20, 0]
  - [77, 10, 0.5759488357027898, 1.4173557201841267, 0, 7700, 4, 6, 20, 0]
  - [78, 10, 0.5545123559920541, 1.4843143452356733, 0, 7800, 3, 6, 20, 0]
  - [79, 10, 0.8615686993934574, 2.103547625532489, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.8688853327018407, 2.158344783402172, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 0.8898681633438632, 2.0591351412726184, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 0.845416798536607, 2.0792343507057023, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 0.9583056766971745, 2.150621663429892, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 1.0124646257137855, 2.339980711541948, 0, 8400, 5, 6, 20, 0]
  - [85, 10, 1.0209276293909715, 2.4127321434707496, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 1.1213109614155357, 2.6301348541849703, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.1674735437994113, 2.6613465629509516, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 1.1115914005952547, 2.3826533193472863, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 1.3220251738226938, 2.551648669231821, 0, 8900, 8, 6, 20.01, 0.01]
  - [90, 10, 0.9842872651214399, 2.1941936058447506, 0, 9000, 5, 6, 20, 0]
  - [91, 10, 1.2390325518877967, 2.1931724471048644, 0, 9100, 5, 6, 20.01, 0.01]
  - [92, 8.750622197702729, 1.1225066737673182, 2.0385264054980037, 0, 9234, 5, 6, 20, 0]
  - [93, 8.750622197702729, 1.255608995006197, 2.4734294789586624, 0, 9300, 6, 6, 20.01, 0.01]
  - [94, 10, 1.2865969161638433, 2.502788044676192, 0, 9409, 6, 6, 20, 0]
  - [95, 10, 1.351930011922914, 2.6063601567410375, 0, 9500, 5, 6, 20, 0]
  - [96, 10, 1.306086516735848, 2.5307884478556466, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.2215305880713454, 2.419510676703546, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 2.1476888721594225, 3.0525104631380957, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.344648044568955, 2.8490114781052602, 0, 9900, 11, 6, 20, 0]
# checksum fnv1a64 058e717ec4336a6a
