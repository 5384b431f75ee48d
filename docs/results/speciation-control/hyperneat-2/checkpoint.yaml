taugait_checkpoint: 1
generation: 100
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

rng: 5814012752197848819 18130023685793958460 15328064356339412187 10588416981427898647 10810977648988178792 283571235572049905 15050196392399097539 8757786080769924272 13902470365775614754 14719508246157412493 8567919898733273218 11707190391261618761 10734076469307757004 11645415178895716293 10176519307775222659 15866947723275349294 7809825012937947589 7216580638936749639 5708311238294904446 6755594330899382105 10568622390551465181 16306415217428903266 10685418695529473077 15873718710036854772 2910837819775542702 7632390773923335763 9036411964206383766 18366041006735983103 14265284814343179968 17076366447395221372 7026659373089746356 16895388961575846461 12454430656968017197 7082837150191055059 6573631681462137123 9403027459400899245 13083798722735163985 13229367661000818730 10378283026692301200 14721849536170465469 4974993102952364593 5449316994149717091 6604059496444945800 14168265027625780279 9014245680791808698 9646950023325769842 1563633247067628216 3866504550708718971 2486388894533460485 4315332151557076265 15997676278179372926 4317100925802009372 16646583325726702431 2213184328154227212 4988781560193197212 1537245455117958927 2125986444800099251 17760281399448986951 17077178993983812753 5405200645681196655 10369472883798183586 3211915842509105909 1320146835366047087 9101251303500595328 1706038337900565438 15980725904601100491 2299168748385056085 13561002825501293028 7719167660048197152 2459985745215955139 9523968071627841314 10644296065133536913 8169002890323543723 10210689397715448581 142951082299901553 4796254159584961149 12435862317255023751 8458577554437784107 1178315604294254604 11189874930868385838 10152939067967245413 5915978336595919811 13709942854020640274 5370576931555674689 4221294551101893996 13875797010307414246 7743542928860105328 13487717268076248315 4099505171003194378 18349060374975331966 3520542513845534240 10442562529521445916 1928712038962809474 14925858246879855656 14483102439589487706 15982729636334650144 2077493455023891474 3613786220213788136 5861491045375402523 7563935272117040138 4458121675196843599 13999380369884271591 4576119821049000455 15813749070155931774 16273533955721656066 6560604182530280507 3701696015421404269 4919572482195978318 6244584255587598473 17892087000336392437 11028767145351091831 10999703358400945243 2823340263479445057 8871683306954246880 1371489611062893813 3779932536715092932 4618434858067762229 13430987240682842198 2081993304376363435 7293038257475509489 6342343112222559979 2625779210953713404 11623218759114840448 14106619566991817160 17330398035414663164 3843842533299094886 12515385771995204571 5183669288413938393 14138146369810959946 17982532142420432119 7496275380095071332 8371399272914638853 238683211338520746 10772011705165600622 15420688369150487993 17810976043802744550 3344397075329273832 7665903043835835224 17591893470299035962 17382069285079758505 7012283460076781031 13967552657088155740 4974498015428343524 4019272740728328533 4194550537244603582 18395820163644460893 12993340294092586534 14641845040388255587 3413183415338204643 1365352357552020291 14323650470543270531 1477447130571274060 5445242784546803804 13105346495927638795 17227434387135146518 4687000099023668660 8958504780238872821 8532050061555764148 5052443081862231784 10553142738364875634 18380141702958002821 13226004039653719529 9813790059910361104 16380444606803515281 11917559526119753268 16409841566846600730 14834077146914682760 2207960893442582070 10171145191028077358 13448298145757526067 7119173752197515883 6920475022840796119 14331122940180788535 17868272127286038418 2939932307478948312 12371188191216591077 8394912170245366565 14773308360234776609 2139303694431761953 295235442856316973 2111836052931351123 12210352730657030093 16676618254765272709 11724946868104472805 11610881409367976593 1128760080822547861 3916207072234339060 6703212870921527688 15001739002594286404 15592815635999622628 4580985905321641990 13425068793850149447 1637866126446391294 9753530832271696743 1664016644394543213 13238591406672944693 9688395776390964959 9080507125332395420 1599684152792631003 1822327385697295859 3481526105328049339 17063320633379047988 5441428419887348497 5721723243860389193 6706962044581572222 2223180058416572969 10167021691248165284 14527800442268548114 17515130663350740595 15081966300256617728 9479866923736621991 16062573924199187720 6019789533780009441 11441189458199873230 16525958371837906099 15077135044571772257 2130333761588120840 11325413827052965202 6766391214062368804 12140703660018181487 8491375673537631412 14310802481072685031 8938266827188015261 15727772572800747147 2109784920358827650 11835863999068260480 7011369794458558650 13492892427415927086 16462488224791948385 16444905191656385072 14512628016220955896 12135761304289488977 14121438031993942368 15036040041551325373 8505999128361081212 1455659960883519122 2071295473072869331 7518490640866567084 10429932812995904042 5295200006487990051 18003698910638333601 642633614645447310 5110785756787794526 12756899066052963968 6701245981394273307 1566383694670814338 743934211091323096 9547617136706747535 13334713958604021451 13699272685597922220 14540594147104823967 17805033411170265366 2761161471630274086 6558733942759880028 11841980542057139578 10814022617275365006 6254369054434152857 17596613210949393153 542319367930196262 17665490559708289215 11038219803299799865 1531598405704969763 14864678597771133269 14804069666300219851 4139400862754621288 17005576543504606943 4338129557193326497 4803220128446745404 9512464983009412409 4046571070431660260 9624667941288093547 13979135910351933408 16714764828731745002 15491611163304299644 1165945101295038817 17658031196649569071 8251988172963020712 8376046724520872307 2905471642248954146 18232283757341482611 17659260165879332327 3978522593741252438 14318448158555861631 10428573860797798058 6528778387400718454 16685346859325198334 8557218663287488583 1357313656490725261 6076659273688732255 10373229645262249852 15817375201828785107 379883084478295451 3662045362661030853 17312315080813140904 5831824133202332586 7174558487148663073 1245700221356935881 11783790909764697453 13910871753458498846 17708436308847097528 17010906196532341909 5384026702054968147 13428663150859059384 8263737218172302228 14721268408082669932 1912797122047269328 2536561802304736908 1766278756093129806 14636307102783742377 373675211778423270 8396216785939072661 10619312634376018724 277
next_genome_id: 10100
next_species_id: 96
threshold: 4.500000000000001
innovations:
  next_node: 10
  next_innovation: 16
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 9, 14], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 5, 13], [9, 6, 15]]
  splits: [[0, 5, 7], [0, 6, 9], [2, 5, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9060973761022029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3015481143845276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3980706687412332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.005299437414514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2702229480573126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2602520247105895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0370545831887146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09994801567742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4673378242640693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.312503506211555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7408685202181384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6542488405496414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05020126807014769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24935064327494305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.376876964871242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9993549769509925, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0009409064990256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4727284032431887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3190266583391979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6980939441238851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1794301671775178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9502509448362085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4701626363350746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2547361266585049, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2536748729095555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2237424508605361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024771242781694264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5918957306893926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.796836072346355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.254507213212946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8661760207129314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7649479374181265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7013318618182716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5222545670020575, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0009409064990256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.647379476026207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05315655661213179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.50507185916702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.796836072346355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.254507213212946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1849480905528635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2411539458352845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.412262173072289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6976523510780901, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.301608541878198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4727284032431887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.113686947307606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6980939441238851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.254507213212946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3910864312239519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8633085656354167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9993549769509925, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0009409064990256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3756108986914666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2972953969313645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5647944997557197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4833275864974196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7495363053955553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.562955061629836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.254062113102833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9993549769509925, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09994801567742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.535686940177449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.866932571717911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.919238032192556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1180304914820143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7489939229047659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8606325289612676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0370545831887146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.895070670419167, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1283284268203586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0764760898395254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04045767714424368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.051916224198925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.796836072346355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2602520247105895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.077254354833653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44337830300734615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.12054690134398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9993549769509925, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9202387181254972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5376556222142692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3980706687412332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.16527563339283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2702229480573126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2602520247105895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8606325289612676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0370545831887146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5543964838453634, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9202387181254972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3015481143845276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3980706687412332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5445377467251458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7871727469103372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7489939229047659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8606325289612676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0370545831887146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0009409064990256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6224699410997271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6380654947965658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5918957306893926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5270840928601523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1935102693413231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8661760207129314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8891427835444454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5633219494671216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5222545670020575, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09994801567742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.102518014621409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7408685202181384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1145507042056872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.054883057016457015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2195716032786608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1216565801550633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.321567568929579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.303732185114696, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0009409064990256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4727284032431887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3980706687412332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.005299437414514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6980939441238851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.750167650790184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46501171270908737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8633085656354167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.338497406458095, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9465708029692625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971448104148422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6906615923565047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.051916224198925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8890469996942727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2602520247105895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0184478678263895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2411539458352845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.879854964541184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9993549769509925, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9060973761022029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.040446512871457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.391726939103771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1059949104179232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2318502146857297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8475748925863438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8093550232095663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3202519236095225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.391726939103771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1059949104179232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3583626108726332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5481061019558533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6047445195764634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4132427241835988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.699250488349033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0210588268465606, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4064859132256081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5524151733071254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3010767017136717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.01747143051428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2889356260991205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4049130944812427, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3583626108726332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.624764969765855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6047445195764634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.991298518878926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9060973761022029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4052115146662834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8122932303224006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.659359970379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23716798199926414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.253729969091416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3010767017136717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4399700812496423, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9060973761022029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5483046952656405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8122932303224006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7760761808755405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4038521752160087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4545273315467189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.557542674495307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5483046952656405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2567125466243203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6429310558522467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8283788062101509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0786171075557736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4545273315467189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.120845448062037, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9060973761022029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2895881726059883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8122932303224006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.371920486755108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30426328326788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4064859132256081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3010767017136717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9060973761022029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866406827167332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3537227814481105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4038521752160087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3583626108726332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5483046952656405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.624764969765855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.888318202272537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4038521752160087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7921637968515542, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8309559537042901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0986160744436018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.040446512871457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.628177695593795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.391726939103771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4250412494567546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.801120246975454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6875285475936029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19967532763573592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4095018784561242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.040446512871457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5740493438851204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3010767017136717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1059949104179232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.834311863956384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4064859132256081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3010767017136717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4049130944812427, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.993334348859371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5111200862341274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.887649770329576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04781574989181331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.969043238064772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.019945871192516507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9147887790691769, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48125610853581824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5169080577564875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8583387088627807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936153152066177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5374587386106087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3665525913906299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4693049563162932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5270935130364007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8717041668999124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35853513714021457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0013271099083185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7202705342308438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3906465440485274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3310646714403984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36589609100533227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.550661249542685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3499800742587166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.85161444773206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9514985019191746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9907138123949613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14752857988107748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24518864284321507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162827194753304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3425962376784253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5604474327462443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9202433003895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3453819319664837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4097760539201007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2168689153929375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7553617308200863, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.108589465383017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2106652501007689, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9124102978185635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0376794153171507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4338693598696777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4937767548836076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6097460301476454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24209033065476127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18369416814920192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49969977265033727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6316915659716054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0488394634260922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6783806722091552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5354190349418912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2933887544095355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6097016621055715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6079738300268074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2513273538312943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8656249778387233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5857351436142433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.659787648505975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12515196953483587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3956520627146314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.807981820466542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7846105024902734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5275677211397727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23072363213826108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8284358079884506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2451681665764902, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7897853125644301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6705185904173474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1387240948711919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527107729208085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.959980401978066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9572890120856117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529461631271049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.465853420868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6135575281390304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2680970916741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.914152685780944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4953841526940297, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.909988507711231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19017477313908526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6904031512271178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.934161958985023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.968899000047577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.823696463560698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7478105226559215, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.909988507711231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8397378410668677, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0552790027435588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.964913436247057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.876690021885961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7288146753806413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05066168408536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.934161958985023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.841294815538812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.794030809590269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.909988507711231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7891187766487503, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.044537898831678496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.934161958985023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.445902437938174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5200357355108154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0940457257365652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.405223658038815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6459338138039925, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.044537898831678496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6596094991061898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7308157342595907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.934161958985023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.841294815538812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6904031512271178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3422009514735223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1581374735488144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.909988507711231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18324500203339333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.701720896792849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.934161958985023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.841294815538812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.158407909827853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3629788978557218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.841294815538812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2026096047744184, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.044537898831678496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5003572005229104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.654181065792148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.823451166940506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.611104163758259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.979432111854583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.909988507711231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36939848269061665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03876360172683424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.2766595356816515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1608242921820215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.372160274969487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4043214107116164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.196346205345239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8341429929878277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1443974437695346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.434145943027635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37712043718334476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6922512081349006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9289181693426409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1903798449374077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.253038877980386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6972284649318237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.585740159501804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.213815354085654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16065148922589323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7032703388514318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.912412190677669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0598448537003524, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7212720289569976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.938295104149763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.152482512658024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5016172642773796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.6618779383351505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.694556276184294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9161623455968251, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7825472764019005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16537881619520928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9030806665391977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7971401786904707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23931341031788755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9759640477554345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.152454823767412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2360496632578689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.794855170270214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.006113218842778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0246923776007273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8185423634308573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6942697382283018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.340975570142051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.362945766822382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8199287542697126, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20006035887031814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3477439427903097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04538986642207876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.385333491938546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2979102820640733, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.026677822349297615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1622119722764386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.241286085440887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4144248092917141, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39537311034563904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.147134290671365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0970435711974698, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7680951176993807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8113599502414779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5046989138226258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.179896000875664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.420445666665471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2376842547871867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0820577022004327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8389240572425984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8773021165501774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6816513057045549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.684304768248076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7463008659063849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.271319573225566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9521140627505353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4385176281358611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8137263288649673, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.28501418697454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5370957224541297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.421016856008762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10004, 10005, 10008, 10009, 10012, 10013, 10014]
    representative:
      id: 9975
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.68621294589543, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5615458923977308, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3980706687412332, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0795545102503787, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0110517068955347, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2814762991183806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4422023808502451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3974565141570371, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.568283229191376, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1802165036661012, enabled: true}
  - id: 90
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10003, 10007, 10010, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10062]
    representative:
      id: 9980
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6892859130814468, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.639159783386779, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2168199383262708, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.056176492088591, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3010767017136717, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3295133209268535, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9915942084624556, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.597525839122163, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3514804827696649, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7710957928158733, enabled: true}
  - id: 93
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10001, 10002, 10006, 10060, 10061, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10072, 10073, 10074]
    representative:
      id: 9905
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.21089158500711308, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2514267392350766, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8850564793589555, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.2270669282159288, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7988292824360126, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.515794667203667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.0662661236121798, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.8669516039009992, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.909988507711231, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.559502910715136, enabled: true}
  - id: 94
    best_fitness: 6.666357201590437
    last_improved: 99
    created: 99
    members: [10071, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9952
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.169809637857429, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7641633453058101, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.04269148177471216, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9356607954083938, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5356257930737376, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8499132186649438, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3486267646934207, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.888193996132081, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.891588173908153, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.182875581812855, enabled: true}
  - id: 95
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10011]
    representative:
      id: 10011
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.0009409064990256, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6224699410997271, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6380654947965658, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5918957306893926, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.5270840928601523, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1935102693413231, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8661760207129314, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.8891427835444454, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.5633219494671216, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5222545670020575, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 383
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7742960011666438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5019890758877825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3445747707610438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19534829613773996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531426201456817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3378957597953067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5825038562905132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15905337523442342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5475393821344305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5962607776503006, enabled: true}
history:
  - [0, 0.0067346770049018425, 6.734677004901842e-05, 0.0006700919012848173, 0, 76, 1, 5.7, 10, 0]
  - [1, 9.904085575119352, 0.17061984689909157, 1.0182986052498513, 0, 176, 1, 5.4, 10, 0]
  - [2, 9.904085575119352, 0.6677499584043186, 1.6136224317793175, 0, 200, 1, 5.1000000000000005, 10, 0]
  - [3, 10, 1.0309473290157494, 2.0559517670590552, 0, 383, 1, 4.800000000000001, 10, 0]
  - [4, 10, 1.4960394329441076, 2.233315500472008, 0, 400, 2, 4.500000000000001, 10, 0]
  - [5, 10, 1.6751451398780057, 2.6093803184406887, 0, 500, 1, 4.200000000000001, 10, 0]
  - [6, 10, 1.3901602368577155, 2.027168088715406, 0, 600, 3, 3.9000000000000012, 10, 0]
  - [7, 10, 3.0884934674962032, 3.058970431291906, 0, 701, 3, 3.6000000000000014, 10, 0]
  - [8, 10, 2.6570989282927426, 2.9548319059517216, 0, 800, 5, 3.6000000000000014, 10, 0]
  - [9, 10, 2.1488763399830346, 2.6517215140351427, 0, 918, 6, 3.9000000000000012, 10, 0]
  - [10, 10, 2.304039539952665, 2.812686181561694, 0, 1000, 5, 3.9000000000000012, 10, 0]
  - [11, 10, 2.4769968195568595, 2.8323581144914476, 0, 1100, 5, 3.9000000000000012, 10, 0]
  - [12, 10, 2.227547019914949, 2.6313591467967163, 0, 1200, 7, 4.200000000000001, 10, 0]
  - [13, 10, 2.7371450124419385, 3.033279688967087, 0, 1300, 6, 4.500000000000001, 10, 0]
  - [14, 10, 2.310210013274784, 2.7825065990135585, 0, 1400, 6, 4.800000000000001, 10, 0]
  - [15, 10, 2.3882055195851155, 2.959689081346464, 0, 1500, 4, 4.500000000000001, 10, 0]
  - [16, 10, 2.4652784263791157, 2.8221781907596317, 0, 1600, 5, 4.500000000000001, 10, 0]
  - [17, 10, 1.9739546988058458, 2.5764537271444223, 0, 1700, 6, 4.800000000000001, 10, 0]
  - [18, 10, 3.21977582478186, 3.329762882929408, 0, 1800, 4, 4.500000000000001, 10, 0]
  - [19, 10, 2.685208733287553, 2.9875038744144016, 0, 1900, 7, 4.800000000000001, 10, 0]
  - [20, 10, 2.7593332897775578, 2.799777049086623, 0, 2000, 7, 5.1000000000000005, 10, 0]
  - [21, 10, 3.2795464137397388, 3.3383803122519478, 0, 2100, 5, 5.1000000000000005, 10, 0]
  - [22, 10, 2.759150993714521, 3.0309534047166884, 0, 2200, 4, 4.800000000000001, 10, 0]
  - [23, 10, 2.424225431913769, 2.8062752719556108, 0, 2300, 3, 4.500000000000001, 10, 0]
  - [24, 10, 2.6462419802819572, 2.91239597340112, 0, 2400, 3, 4.200000000000001, 10, 0]
  - [25, 10, 3.5748271828740292, 3.0536478228858717, 0, 2500, 3, 3.9000000000000012, 10, 0]
  - [26, 10, 2.7206405498212636, 3.0093777177775087, 0, 2600, 3, 3.6000000000000014, 10, 0]
  - [27, 10, 3.235860646933345, 3.4941920994083993, 0, 2700, 2, 3.3000000000000016, 10, 0]
  - [28, 10, 2.874089976272414, 3.095444805288316, 0, 2800, 6, 3.6000000000000014, 10, 0]
  - [29, 10, 2.7104250874582165, 2.9321342341374415, 0, 2900, 6, 3.9000000000000012, 10, 0]
  - [30, 10, 2.259385621872419, 2.8524826676249586, 0, 3000, 4, 3.6000000000000014, 10, 0]
  - [31, 10, 2.7021815817829844, 3.3379184751963327, 0, 3100, 5, 3.6000000000000014, 10, 0]
  - [32, 10, 2.4075463896043554, 2.748422397313464, 0, 3200, 7, 3.9000000000000012, 10.01, 0.01]
  - [33, 10, 2.399729230769665, 2.7188657522046924, 0, 3300, 6, 4.200000000000001, 9.97, 0]
  - [34, 10, 2.935340063280287, 3.2951289963674735, 0, 3400, 5, 4.200000000000001, 10, 0]
  - [35, 10, 3.148714193247683, 3.4861909166440364, 0, 3500, 5, 4.200000000000001, 10, 0]
  - [36, 10, 2.857451426107937, 3.015196362990526, 0, 3600, 6, 4.500000000000001, 10, 0]
  - [37, 10, 3.0678110876807962, 3.4936839328632816, 0, 3700, 4, 4.200000000000001, 10, 0]
  - [38, 10, 3.311274298138557, 3.5197742244106185, 0, 3800, 5, 4.200000000000001, 10, 0]
  - [39, 10, 2.5123983654823205, 2.932402484440344, 0, 3900, 6, 4.500000000000001, 10, 0]
  - [40, 10, 2.574077573061889, 2.923496919003879, 0, 4000, 4, 4.200000000000001, 10, 0]
  - [41, 10, 2.926250064616864, 3.335930955360941, 0, 4100, 8, 4.500000000000001, 10, 0]
  - [42, 10, 2.843403333052242, 3.1567871562070176, 0, 4200, 6, 4.800000000000001, 10, 0]
  - [43, 10, 3.0668008813644603, 2.9240971952838755, 0, 4300, 6, 5.1000000000000005, 10, 0]
  - [44, 10, 3.1742213108935378, 3.137424283602437, 0, 4400, 7, 5.4, 10, 0]
  - [45, 10, 4.106036392121564, 3.7502196637155714, 0, 4500, 6, 5.7, 10, 0]
  - [46, 10, 3.2383894306895797, 3.6243647438122713, 0, 4600, 5, 5.7, 10, 0]
  - [47, 10, 2.1455686587134353, 3.0512324621457094, 0, 4700, 6, 6, 10, 0]
  - [48, 10, 2.7486695472609095, 2.9195207807629724, 0, 4800, 6, 6.3, 10, 0]
  - [49, 10, 3.121706136299999, 3.383682642227422, 0, 4900, 5, 6.3, 10, 0]
  - [50, 10, 3.3572495377449525, 3.7096389609943756, 0, 5000, 4, 6, 10, 0]
  - [51, 10, 3.434609833594235, 3.8769678955534026, 0, 5100, 3, 5.7, 10, 0]
  - [52, 10, 2.7853245011483314, 3.8363903388996055, 0, 5200, 3, 5.4, 10.01, 0.01]
  - [53, 10, 2.365745300740931, 3.1704626779464182, 0, 5300, 3, 5.1000000000000005, 10, 0]
  - [54, 10, 3.5447646934966666, 3.866519193793006, 0, 5400, 3, 4.800000000000001, 10, 0]
  - [55, 10, 3.800157295723258, 3.9200911372126455, 0, 5500, 3, 4.500000000000001, 10, 0]
  - [56, 10, 3.4354439920854007, 3.9047768370159894, 0, 5600, 3, 4.200000000000001, 10, 0]
  - [57, 10, 3.429216250558156, 3.744256100128825, 0, 5700, 5, 4.200000000000001, 10, 0]
  - [58, 10, 3.328826385776639, 3.4684877235678817, 0, 5800, 5, 4.200000000000001, 10, 0]
  - [59, 10, 3.4656014892138716, 3.6944495763607184, 0, 5900, 5, 4.200000000000001, 10, 0]
  - [60, 10, 3.8029163509087067, 3.7929172849486577, 0, 6000, 5, 4.200000000000001, 10, 0]
  - [61, 10, 3.479674953262897, 3.921343522387723, 0, 6100, 5, 4.200000000000001, 10, 0]
  - [62, 10, 4.105504455250878, 3.8453114886188073, 0, 6200, 6, 4.500000000000001, 10, 0]
  - [63, 10, 4.453158530335505, 4.35065644795908, 0, 6300, 3, 4.200000000000001, 10, 0]
  - [64, 10, 3.2871359572416674, 3.845492029600954, 0, 6400, 6, 4.500000000000001, 10, 0]
  - [65, 10, 3.891199431013996, 4.063726387186431, 0, 6500, 6, 4.800000000000001, 10, 0]
  - [66, 10, 2.9724057514832434, 3.661293498509429, 0, 6600, 6, 5.1000000000000005, 10, 0]
  - [67, 10, 3.6361230638446784, 3.80419520375795, 0, 6700, 5, 5.1000000000000005, 10, 0]
  - [68, 10, 3.9923365220234914, 3.9839942940989173, 0, 6800, 3, 4.800000000000001, 10, 0]
  - [69, 10, 3.787204600361035, 3.9823613970042637, 0, 6900, 6, 5.1000000000000005, 10, 0]
  - [70, 10, 2.6860878497507876, 3.770452510930809, 0, 7000, 7, 5.4, 10, 0]
  - [71, 10, 3.9920221504936784, 4.082178316019122, 0, 7100, 4, 5.1000000000000005, 10, 0]
  - [72, 10, 3.3664777264089087, 4.129098924559907, 0, 7200, 4, 4.800000000000001, 10, 0]
  - [73, 10, 3.8832641836204322, 4.145856239980907, 0, 7300, 3, 4.500000000000001, 10, 0]
  - [74, 10, 3.098745503730143, 3.8056793411400527, 0, 7400, 3, 4.200000000000001, 10, 0]
  - [75, 10, 3.1270424307059868, 3.8335987450647413, 0, 7500, 6, 4.500000000000001, 10, 0]
  - [76, 10, 3.0910721949870315, 3.6151667881994647, 0, 7600, 6, 4.800000000000001, 10, 0]
  - [77, 10, 2.6906146903079047, 3.54360195604323, 0, 7700, 7, 5.1000000000000005, 10, 0]
  - [78, 10, 2.441236645797146, 3.691456915963655, 0, 7800, 6, 5.4, 10, 0]
  - [79, 10, 3.316958129517551, 3.9454435048523195, 0, 7900, 5, 5.4, 10, 0]
  - [80, 10, 3.870540275423843, 4.085192699262034, 0, 8000, 5, 5.4, 10, 0]
  - [81, 10, 3.0555466125389468, 4.0453664276903885, 0, 8100, 4, 5.1000000000000005, 10, 0]
  - [82, 10, 3.3014772244824218, 3.856358651460741, 0, 8200, 4, 4.800000000000001, 10, 0]
  - [83, 10, 3.4049273736160655, 3.705235081836471, 0, 8300, 6, 5.1000000000000005, 10, 0]
  - [84, 10, 3.8145183889760106, 4.056920363020297, 0, 8400, 4, 4.800000000000001, 10.01, 0.01]
  - [85, 10, 3.3773236512010483, 3.6531169697001022, 0, 8500, 6, 5.1000000000000005, 10, 0]
  - [86, 10, 2.9747241567221137, 3.437013948879786, 0, 8600, 6, 5.4, 10, 0]
  - [87, 10, 3.1961661244168327, 3.816753618491889, 0, 8700, 4, 5.1000000000000005, 10, 0]
  - [88, 10, 3.0233175391883464, 3.651364739348497, 0, 8800, 5, 5.1000000000000005, 10, 0]
  - [89, 10, 2.848728504130701, 3.443058751844095, 0, 8900, 5, 5.1000000000000005, 10, 0]
  - [90, 10, 2.7918886693929936, 3.462097206299987, 0, 9000, 6, 5.4, 10, 0]
  - [91, 10, 2.9698938199686955, 3.7516709040746004, 0, 9100, 6, 5.7, 10, 0]
  - [92, 10, 3.4732989951840176, 3.9001704785488167, 0, 9200, 6, 6, 10, 0]
  - [93, 10, 3.2481136387648477, 3.4931602738015766, 0, 9300, 5, 6, 10, 0]
  - [94, 10, 3.2975630433463015, 3.9552844572795154, 0, 9400, 4, 5.7, 10, 0]
  - [95, 10, 3.792493569030252, 3.8007811282596378, 0, 9500, 4, 5.4, 10, 0]
  - [96, 10, 3.5447039646953056, 3.8880364113053343, 0, 9600, 3, 5.1000000000000005, 10, 0]
  - [97, 10, 3.4928364817834794, 3.886662945160895, 0, 9700, 2, 4.800000000000001, 10, 0]
  - [98, 10, 3.4797003709006993, 3.6157131703571386, 0, 9800, 4, 4.500000000000001, 10, 0]
  - [99, 10, 3.608171559070433, 3.618983619213976, 0, 9900, 5, 4.500000000000001, 10, 0]
# checksum b9a748470aabea30
