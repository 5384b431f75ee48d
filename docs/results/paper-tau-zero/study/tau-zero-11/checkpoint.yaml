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

rng: 3680249174121509741 13225601379130439320 7841654008180484264 4387358364697151657 9178304700877109494 10445678501976021263 7273636492966963294 15130203161371544995 12503390551778650050 9224091262687843033 2604780280219291774 1073340094132166187 13324666818637160990 7432618326089791177 14020663336113430601 9031172996478324018 17678429883984780378 12259742427376152540 16664460245469029679 2115277599382618120 16835135529216323075 17920091817751482949 8252682770148613690 5686767556912302880 15420315989383487989 13512146577413482169 5875364424095601839 2232200365781209882 8215266594297637442 1383935296607463008 9500248127541253716 4186016638776541959 14544830253073883061 451791661789771637 10502319907354328975 16315535010851335907 9120989823738526083 10502110931165735900 6648197146853790265 877757767066324417 8672995575994919643 14988425260046797600 15496683489861644222 15535136563237263098 14982737814577931705 2721416649443408558 14752662832413372817 13207120528547776137 14393172383101468415 17708365307313823546 10038728290997197617 4275571034428658478 10204131188141367381 11898787308152060417 7721824549427650482 17381639839599246358 8539103717318388095 6745476044340556785 15756974069681523911 5655419567662015461 7503446916987853124 11901343906909555082 3066463305788880960 14930640728048030286 12664321934605956685 6980244263304233147 3322467005589404979 13069509887454894788 17641414204688853752 9139696203926553749 11806060673914455987 16710239515402563855 12301205023269256715 5190557133483010038 4779508974129161796 534027570047189234 12991897909479205707 1848374830361023411 6590439092154821652 3032993937108445932 15614615953853560382 16890084976901125179 4795390555642391157 3558636206176136919 11052367586485354452 9349004680298423691 2062901696128399718 14438672974629826881 5544943711211797924 8234471272734015239 16323809718445456575 11062444278573136223 12638587757214237851 10268109689900972449 4154903594138385617 17045704655732728101 15337103448886916389 6170352547869667135 13016553792107079946 12949494111137834405 4750876502170811602 17166821109139889941 8723739931698733760 5802434779028193063 13397378248589896508 15160457757411857989 1541348499442458031 6933372953563264342 1922686434252500658 9531078939610958237 16118708876429465491 14655111354005626996 12883263626316712316 17112406384475806754 5408689119365526692 3589804163105384320 2888198329564286559 1925254909545919729 3095233902127740580 17006197597985598691 13434480958551461902 8032669055861158261 18281432572592696136 16376486509994076092 4981911857733375777 667117408394652208 1802230341992714075 4890756066077020551 14998691994338037451 1895003885646593529 2329380275112728984 10586115464557385012 16434092859965788609 6968539684262353958 403318934583934343 4812407337992119860 9860126008249739432 18042281752256466171 11296373756485735484 5575428511497034215 2787613542244632853 5046969726640428264 7217805242488351879 15510934302761148801 2454433791213200674 6411512108062690877 5495988907354303602 3134473887509991208 2134196069077457370 17881554600302628638 15843524540965248906 7801533404904582905 12730027265136951241 1322293229663888355 15203925545220859431 8996372559061736538 7400324319881365649 2215884964857531104 14150236320508172329 11829964351764538386 8230991325399161924 12786962319506327053 678731644232224606 9689258582662620635 9400311857874124888 3460568735144313897 6492889679728073201 4770826429491385672 11128791905860764213 202997806699173210 14834268657091475544 18278603267376417789 16364188977246797281 1299796596499226709 2620486221813403124 17536864101293405732 10984905614830005338 15461432935788910510 2421841757221626648 13405205573493795388 14736251395888524091 17463958831078991125 484195692336763592 4899982951630401984 8407535332791999577 16712410281571652352 16341840754321082759 8906425055814544883 8072018800886230929 4804995630858312317 5778374062068077349 4279848800020092024 11013133085791967695 18392012866615094470 15970834357608706481 17008172202527808923 2692294349903667015 16370200576913087886 11435630253313772448 14747499208503191701 12499924686002334228 8018238880437492451 7287575164520667952 15300861963669990556 7102391422810162967 11535504375705364485 185750390616698868 13262105703602887348 10376266541996372670 13846641177754300273 7562181627454841714 16560878125516712277 12962032423358560895 12337365850572045815 6436628812747524234 17921740896516399372 11850437117162478962 14869437075549834247 13167332290513188179 17262861717006537376 5655171777295346941 2617694245552801783 17865803608325815585 4688988191048555008 16819283803597187307 12918347871249450256 14514630729292401045 15937973076110517395 7278266898821383972 9104194203213945914 2232279545825994179 10021621788634670983 11035596207732503833 12292442447039678871 9241196009661172145 3059361992730558696 9153497454508473051 17467515673729016766 11098785169920024867 3770837350964068526 9472677900315847961 7461679194499292143 16605485557654475183 6152969896991816334 14560962895030808823 4979965550577027503 1031455000070263554 12530387445754812074 11106995064431202216 15222860325573719725 7297067403687055478 4123185604735641438 4975130591507601494 15362918677587922994 12320453406752637760 9365214223728909710 2492312897111537853 17768352098882665943 3178430161043080296 175363852681016095 9670640196619402143 2848150664820571100 17547542683500817641 1597339494764841190 4262269659177965050 4041097649181288619 8101459218633527419 6386700850555108443 5126765494617666559 15620688751661686688 6591822146150727142 6110191301894574818 10802335516588449199 5105677170712958586 1037085318404269942 162497611911358351 510048291364085877 1524554084524901657 3112154841173654900 12563419624243840186 3952306407529155826 10435953987337205369 11920129931125634245 6710755135315028480 17211043629352365593 10382238830040102142 6371036831002613746 18313877520989780305 13209275482150542332 15385561394948183463 5260991022198598479 13910488596706980993 16622419244693277537 4936524867969701731 12183905852242305053 10034842030090658570 14534740001091528723 7253730874437959025 4815732212137691939 3934962876121289528 10743681112203788941 15160865754617001491 3651959277894174493 3224079597946068314 6276061600939945339 14000462602290529110 9046134541248409261 7674792882124721027 15288221865138809908 8963288657267207202 974349302671511102 12125423458089942021 292
next_genome_id: 10100
next_species_id: 115
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [0, 12, 26], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23], [11, 5, 25], [12, 7, 27], [13, 8, 29]]
  splits: [[0, 5, 11], [0, 7, 12], [0, 8, 13], [1, 5, 10], [2, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8867930125079246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.639147397301559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4196756474377791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5864091448045523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33582252210288577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20827669137384644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08670684125959172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.141161851752237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0848093132953858, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02465401765793651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6247988549091819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.032946876706684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.787974814983442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8867930125079246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6677899861855932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8456140702685941, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3030096269690816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5616765213810752, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8787622880814219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21196516390680853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.43896263318597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9192033254784313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.369582326650925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4885185128165742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.417390089912556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.42934015415404697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1251160614532676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02166340974915791, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.053071319801357264, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2625077297071704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9621275745195987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9389725171656452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4370562467576995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.657918199320614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0414013084307748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2284018124492473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27958745711351907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5013817041198037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.053071319801357264, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1264438691480771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.587574176832554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.529845823525761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2858665324181078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29099203056827205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9801696795734833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04088800015380123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.054977845044138884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1664868032231963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3127178189142378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060500521748295066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.026695572904254953, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6513010467072909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07153296526913461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7885210278483297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0978949080847147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4065578215148093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7077997523399284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5025331417477719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060500521748295066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.053071319801357264, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478899773653633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.587574176832554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35446165712126954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1163452455330152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9659356472558649, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26314734636774606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.017862969368196348, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8323129625964565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.173680903622291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2111814584939358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2521471390774648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5792853524323123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.978078849422302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.866568484841027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6616331665831175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1977510989318747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6599679892815191, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.787846644878667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11695719485884404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11253889712250276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3921249741011537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40736937141188695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5436700471241287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6688051222603064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5188593774406062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45050961391880506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5488571559690367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9932154979701818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1831731168230748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6462020092181024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2553427663271557, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9784670357793077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9390909926346471, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36209326659439717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286391488801585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0223014499440915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.579643433011021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6844227985789062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04713610654715994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.908941909822929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4063360448802596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45050961391880506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5488571559690367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9932154979701818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7684126867315199, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6462020092181024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.963467873522513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9784670357793077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9390909926346471, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36209326659439717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8021561420506746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.006288044343217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.579643433011021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45949774453492304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8323129625964565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1032156770294477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2111814584939358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29188724445727476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2521471390774648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19500045396425025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.978078849422302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.866568484841027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45257036458235894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1977510989318747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6599679892815191, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.787846644878667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11695719485884404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23131565124935793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2521133046498325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3921249741011537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40736937141188695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8323129625964565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4368782219602365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2111814584939358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3597607135145274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2521471390774648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5792853524323123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.978078849422302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6834173921106218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6616331665831175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1977510989318747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6599679892815191, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.787846644878667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11695719485884404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11253889712250276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3921249741011537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40736937141188695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32603434909938644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1093196689575398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4063360448802596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45050961391880506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.978078849422302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9932154979701818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6616331665831175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3497850494787125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5412725412824215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.787846644878667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9390909926346471, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0390604438438467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.579643433011021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.851358031305314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2654380134702445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.313544169967062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41514901962905837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2380627824140862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7509995402451304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6868145661867022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9098062304562426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5383938989469907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5945272537137094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3094919325589218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21870651987314793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8315513612362082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.029000262998915116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16559834379938787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.864079503108523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.207142421469425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3805759083581018, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5383938989469907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4367125433668785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28688745949106065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3280169614449091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13754992297755275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7795964299321445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6013256284503617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12211676182692943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2609167730764679, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.049436463832191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.308332907688809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7145867300213866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18799055395828218, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5383938989469907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4367125433668785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24485923471492627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6013256284503617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12211676182692943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6110086400976453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22149664079218456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717409853417598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8026756527191257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7145867300213866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7173219664480424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721602582911746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32798807024913024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4962573076551289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.167915474245723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5846195132978554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0153232130366971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2022683394422802, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9098062304562426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7727146855025864, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7082154805676497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4367125433668785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7766111183806891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.326721554479343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8804966893089954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21600272273252002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2380627824140862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7509995402451304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.899262198844638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9151735220367505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13688852286514808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717409853417598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.308332907688809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5383938989469907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2087938202250676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0414376350346637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029022779333030657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0753922752929714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9127324526026942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1661930393110072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7289858860358988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.642500074498342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.294713186497969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.308332907688809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29266994915325306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5383938989469907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05944794925253494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24485923471492627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4876851184659861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5785915503083474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6868145661867022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.294257604091934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8920372118075974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6696777886234733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.308332907688809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7145867300213866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.968104032341585, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7426163659147986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.533026950356084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3040647605700795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.3167776052344045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7807493870981113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05254089063619649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5957122357120102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3100131164937642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.444859983423727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3382858634562812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.755584804912024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.324274227592617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3905918894348993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4404324782384346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238695796155425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03532371393890593, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9532886914159269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3229360484104223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7004248953289687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5965259152262483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782701754701252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7538557546640908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7426163659147986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3275129788445865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3382858634562812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029229237039218425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3905918894348993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.371935317896767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00816744602363853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8494381131859917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048506958575268655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08059127642764496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0361510100632456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3382858634562812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06018880474351687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3905918894348993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3257437665269443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4068498983134456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1541624843026325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3317993891657235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08059127642764496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0361510100632456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19651176682486635, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8360356781279255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5796068003756376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.28371576793664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8325416902484191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49299636191121327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0625307224632574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7426163659147986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0841824925491013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.416408666226484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5833307899293972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4820954653067027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23478742426958585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9552297005240098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8093699047275329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5133987802798023, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0361510100632456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8125758765860152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40750479179102744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3905918894348993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.097757305847655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7022153942244869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2101133046216609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08059127642764496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0361510100632456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9194966499013644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.281470016632431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.168594658742399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1541624843026325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9961589091274967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08059127642764496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.296324761403757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7957245654735443, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.248608665232767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1067178785235094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.263648395737543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7617319184558047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3743790636035667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4670816001576463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38670417903107834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2844504051647301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22450761433113606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.345156934323416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.02794315528361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7426163659147986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4451488151659826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.29002462246478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6151016752434693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4451488151659826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7815574721584633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0053316133423538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2415186260126096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.55597312724658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.29002462246478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22552396032678373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9335718030288289, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.208959008543202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028901931091116523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9932535335317327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023483018203057426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06924223413233088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4594873654305418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8265703033314034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8237922106418799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32188159166168895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.233816500947663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.1515192540991843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03150130574010951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1225365264327218, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5245216952973465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028901931091116523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023483018203057426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06502556074224453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1573667884502479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8265703033314034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6151016752434693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32461763773306374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8371931866584118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.29002462246478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4763465628267027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2540282638190178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4911651398621356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5206255001557791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.262774776033923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.132713325070604, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4451488151659826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37927496135763084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8753498597081555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.776609756900388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6151016752434693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19078814054778373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26470170651233627, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8497598026929518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08023105310489864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46248002155635004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.8149901491542835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.29002462246478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8588770770002158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8928255680330244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.921030268516781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.478527890377228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3222931773030047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5559785028415205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2928453914414475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.639061307177629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6343436511507186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4679741700394031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3761249676262579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.428486479339252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.013722667076196765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.035556859014519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2359538918526023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0554198852091647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9758932986617324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5380093673457464, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0794614452894717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07368455433712512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6343436511507186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8746708142754747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4173406592501814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6167511199204387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7348674607439948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.035556859014519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24795186375318157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0054826306156373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1220056362695394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1108218462142565, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1877343008607706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8751293861615492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.623257666016608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1352909027237796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25005810659759675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21408290031276778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5206327305954064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5874663694498945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0671821699252606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.079233014267063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.727868069382898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7825494152605674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0992359193566559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.695004398972912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07205374348585103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13381280862312894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4974517557633329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0834404204993664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.497829632594538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6473393186981775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3212272176762634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1165431263882315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8774402785316489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6268299255628251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3222931773030047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8149612525177248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2402180259553788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1932052150041343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37337486361772676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3465629290422412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30252191393095185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10974553535967835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1220056362695394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0834404204993664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.00932508595754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.949101528261904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.451708005529281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3470977818073477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7048377264985927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0232945790153323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4974517557633329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.949101528261904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9050602192395447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1542876442053318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0767617295453944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4184598758640691, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3222931773030047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44865852363724096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.365280155354045, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7994539943536045, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0061049412981788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7575009498016221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.890462361553681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7158877576910179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5752693958810984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35582850799935534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6877784356581498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5614715666737612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5260682688248559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8384624767996351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8563019433469576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3464274393736608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6322743915431781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.059490052541212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.574995725398128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18941142433754327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47156133642409714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2576590843985569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7122581263004388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.024066159544769594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7556724230306509, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15904253968744042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09209774529016299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09930867923943842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.028098845881983983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.013208430774314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3572400546667303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.316424431516983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17633491760873532, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1475454619790657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3721949882180469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.370238712700686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2636358550018743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0190840307080613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7892301996785709, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11576808927235828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2124032327339898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21736143986573953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.006862637435209207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5974679952084985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8350284074860853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1827493566712293, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8259889749874632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.638604550819696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.529732090875667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5733051705264913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.043394492502835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0904571099640419, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6548691441571974, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1672284675146123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3276158959249413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33579315536738275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1872638692564712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.304959997114746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3160071676582694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3462290400320946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7795623132607601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09023153015646967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9261033189304877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.544614216207024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.336666780214515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.819224655955548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09434350617488907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.040928400155248, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1524363831990643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9611448044935553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22564637367719276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9712906671471042, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3924075830618383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3409647044686364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5306305465160319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.020551996511801993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2871013272523911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9317595979207445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2220739968832854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9888459682626759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2863173204994234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6304064374354148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7187800734098403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21805880128430077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4989453615995713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5876873755598371, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06917663732692274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31291894457889324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22057108776986756, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3409647044686364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09939185578258192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9457665812573927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2871013272523911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.994483980263416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2220739968832854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3121537307313056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7716651104548565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07437247213545906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.188784218055969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21805880128430077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4989453615995713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07724243124013952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2561425943840299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03413401864815163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31291894457889324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.246720254506978, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7519607902644618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.940226315256866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5504194706469754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4986727895505214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845871705976577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.994483980263416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4127785035371139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3121537307313056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7716651104548565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07437247213545906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6899324225779211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7113979244503968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45029557530605346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07724243124013952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7676610408032225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03413401864815163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008344252725212775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.246720254506978, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7519607902644618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.940226315256866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8008612246495928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8623815028706422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.473906437901265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845871705976577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.994483980263416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7142267673684632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8253188988882267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12230688861509598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7716651104548565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07437247213545906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6899324225779211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7113979244503968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45029557530605346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11891675809541055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1581261765478672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03413401864815163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008344252725212775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.246720254506978, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1063667617238404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04682065721299239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.332568048094325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.293294611946796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4793357147193948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.610878323058112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27495304885644933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6415240882827336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2188362209723997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3788880260745824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.326520170997623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4187488611974186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6970227705274806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.422394274105196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1602929971017087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7219917807936168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6057120027147864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7125802769460678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7768442532426318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0070398549029522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3888952213432475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.955837920661068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8629454692796048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551394280760022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40273247893853836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04434246708721106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16548953533352484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8744524576994936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7205674415221373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.575422223428727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0186914114507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.173167525859391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47483102084911133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0909926448812532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3293202767860135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15583588126141612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08855666061519944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.384275084263665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45279482240337166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.728842834049598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.52849951529394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3053157100088262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.246862646866277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1359457109285924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3297296764274955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3250843892303479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6389113094271593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7290435553452108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8458601959454617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7805171598853609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6324361942772017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055174132342952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.151975846848704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.249504813472289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5870211514086985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17937118154577497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3199110939803771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5828734656596551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2640867631806714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16165557893120774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.462382743250462, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482793909766658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3406381486948846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8746533810471124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4640975888936454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15317781889941595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2033250051631224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24070436609562432, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5787533073901279, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.635363377005182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3193789654102623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7986133067974623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.188918989101769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29827762911290545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5262097516807136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729785098952874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1832358273321653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2840432181112151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3165669267519506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9689284600667492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5744410778996798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1574791922424317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1434933491624418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.890772273516542, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3323188479784759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5425461509299636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.862255210917801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49038721491012804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.851325640213508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6376263748435593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24176481436105168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6522066160543402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8388035802432807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.729143318628286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7942294661731393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7777964362034488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6683504457578409, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10127357606205839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6970116007477367, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2966070601813675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.007403510400742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41818021376522774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.548632298743527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.542174959103469, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45815639929993046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1953634583438486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8578054606642371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.96027355536528, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8643763182767357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47733305878754756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4802674139843695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9900600015890622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1912483036271129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.068831956896571, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.190551328577959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18699555081889863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6800355843469162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1464362425656636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3157867283494875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8056469517860851, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.190551328577959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.689688805687011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46638577514821644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22005924163234047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42509746013134053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7723271719308158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2636039675981787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9082455210157603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1464362425656636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.404972467414367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3157867283494875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8056469517860851, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4195744123818923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5494544280301277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1231997962995326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4631953012499487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22005924163234047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8942071216460709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7723271719308158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.906973827019859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42851812955788604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9389405078478905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.571760904714728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5922221875055698, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35315781532983204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4194273850956181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05964941733769222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.27420970211022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5608579305808026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3764301946366307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6107007413708918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5903609938422072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.637676841366139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3720569433604553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0416145578015112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7743715756967187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9542394854346288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.589988907466091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5408234882162061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18699555081889863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3754556102206739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6800355843469162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3408028529561426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9389405078478905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8159212829738134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0838402430127485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04729496856252388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8454764895632769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.27420970211022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.537180420238475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.13722607495583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6110256918179124, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8871350700898091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3720569433604553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44556770250428535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5401951677619313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5736820230060786, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4319435885960827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42757105406318463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08678616443679328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8047405919046826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1266021081918898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9389405078478905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9492215389881125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3739495984022214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05964941733769222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.27420970211022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5608579305808026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08231165393768392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06907913681224143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3720569433604553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0416145578015112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4771939813627717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5401951677619313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5736820230060786, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.005112071549829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9668859202544458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.820642791693123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028743048442743224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6833041845579118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6800355843469162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4310785770486614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1464362425656636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3720569433604553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0416145578015112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8056469517860851, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3043009956351388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7888165016238977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0838402430127485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05964941733769222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.27420970211022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5608579305808026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08231165393768392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3720569433604553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0416145578015112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5401951677619313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.99310301045415, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3027268417353397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7043966318763086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5423020274834833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23474131392984554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6041115194187063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.999953473203913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0395154421104211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4211391527273072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03428389639133167, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3027268417353397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5423020274834833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20304293054510192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3315644747449671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.999953473203913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4387331163110841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1942203331485188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3128163079885147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0395154421104211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7969216232821639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3027268417353397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1382008992975532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0568805259426797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0658326847653617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.538529406458458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017897660016110928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46041023449291385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0484270722456845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2065545574492575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3027268417353397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.103715676579712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5696714663281431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5423020274834833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.783274943486621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6679409094479447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.999953473203913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2119330418069243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0395154421104211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42722424275638593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2170048305360472, enabled: true}
species:
  - id: 5
    best_fitness: 10
    last_improved: 6
    created: 2
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.14831548804040684, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9900114804458048, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.108213144738054, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.088190767846027, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.060500521748295066, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.053071319801357264, enabled: true}
  - id: 76
    best_fitness: 10
    last_improved: 86
    created: 76
    members: [10008, 10009, 10010, 10011, 10012, 10013]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.32603434909938644, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2537973843557135, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.099497597065518, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.15313909873957948, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.12903937247264596, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.5488571559690367, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9366223479716247, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.994598061859898, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.37639415602471693, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6462020092181024, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.25567506235606, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9784670357793077, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2568889105678243, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.36209326659439717, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0223014499440915, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8475025845100381, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.45949774453492304, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.3394457183754542, enabled: true}
  - id: 85
    best_fitness: 9.925400016051281
    last_improved: 95
    created: 79
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5383938989469907, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2553937015367178, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4487100671869513, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.24485923471492627, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7266872418413968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2546885473120357, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.234797932167968, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9031052212144766, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7509995402451304, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.12211676182692943, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6642677764918338, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9098062304562426, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.4247188763414655, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3072719861064268, enabled: true}
  - id: 91
    best_fitness: 10
    last_improved: 87
    created: 83
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10096, 10097, 10098, 10099]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.383399678689033, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2519947258665218, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4737865404961258, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.568600506077046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7321875398319613, enabled: true}
  - id: 93
    best_fitness: 8.375803246125079
    last_improved: 87
    created: 85
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4451488151659826, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.29002462246478, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6151016752434693, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 97
    best_fitness: 10
    last_improved: 91
    created: 89
    members: [10040, 10041, 10042, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085]
    representative:
      id: 9952
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5878037218063124, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5145835486929702, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0487214096587185, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.811448912151317, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7373517612371235, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3383466348052484, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.36074243419063146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8138845163869453, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.4060627404743085, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.123155499030809, enabled: true}
  - id: 104
    best_fitness: 9.809112736404524
    last_improved: 99
    created: 91
    members: [10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.681743709511573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0385787344012374, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2882518026199814, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.262582161196479, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1041586595604898, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1978193553150687, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7761416313365124, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3275157162956002, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.43676171139563874, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.017366534964463, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9940851722159152, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.327100064753843, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 93
    created: 93
    members: [10062, 10063, 10064, 10065]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7519607902644618, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.940226315256866, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7172353962660392, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.473906437901265, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.845871705976577, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.994483980263416, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7142267673684632, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3121537307313056, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7716651104548565, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07437247213545906, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6899324225779211, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7113979244503968, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.45029557530605346, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07724243124013952, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1581261765478672, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.03413401864815163, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.008344252725212775, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.246720254506978, enabled: true}
  - id: 110
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [10044]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2233703179944424, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2725706164615247, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.212215496004941, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.46648453894169056, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.947656910576716, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6768725084191636, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5564462122266376, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.010303983978825926, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.049906408260426, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4171339599195747, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.257666292203046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.397432337507204, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1169722814087577, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1856677819200818, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0659035413852136, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.833880928553798, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 114
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10043, 10045, 10046, 10047, 10048]
    representative:
      id: 10043
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1877343008607706, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.8751293861615492, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.623257666016608, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1352909027237796, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.25005810659759675, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.21408290031276778, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5206327305954064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5874663694498945, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.0671821699252606, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 430
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7751600468077323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5089830078278457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.037877784073432785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1437449099051562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09486773346343946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7788217172418739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20959788169772398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46691888120408787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6674310257170875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.91067192452686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7613707167502779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23020630179677123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2598403460176426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8031270254133193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7926322001084317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3764902420981628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8101744966553608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5338732451435095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20868546184100667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692205565697856, enabled: true}
history:
  - [0, 0.8933388333308094, 0.024644548662738068, 0.12551961910328363, 0, 71, 3, 6, 20, 0]
  - [1, 3.9510706103292614, 0.1379250352850122, 0.5204540657763193, 0, 118, 5, 6, 20, 0]
  - [2, 5.305834316227585, 0.37765490127752555, 0.9744864617600077, 0, 282, 5, 6, 20, 0]
  - [3, 8.375803246125079, 1.4722115548780683, 1.9784613579289658, 0, 354, 7, 6, 20, 0]
  - [4, 10, 2.123780025138405, 2.546711144764101, 0, 430, 7, 6, 20, 0]
  - [5, 10, 2.2633167962744993, 2.8697021290629507, 0, 517, 7, 6, 20, 0]
  - [6, 10, 2.3295161971273983, 2.7581424795242073, 0, 600, 8, 6, 20, 0]
  - [7, 10, 2.478385673582073, 2.8334564572093996, 0, 700, 8, 6, 20, 0]
  - [8, 10, 2.0675540713613487, 2.9469404496644103, 0, 800, 6, 6, 20, 0]
  - [9, 10, 2.1069425640254487, 2.7303379310042506, 0, 900, 6, 6, 20.01, 0.01]
  - [10, 10, 2.2788124362533266, 2.912266990078256, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 2.91496678312176, 3.394242998862376, 0, 1100, 6, 6, 20, 0]
  - [12, 10, 2.4414942563468465, 3.2868031243544724, 0, 1200, 7, 6, 20.01, 0.01]
  - [13, 10, 2.4253081968949584, 3.056103147422879, 0, 1300, 6, 6, 20, 0]
  - [14, 10, 3.0325589098837558, 3.635500638712492, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 2.7825243195226843, 3.0330978351551754, 0, 1500, 8, 6, 20.01, 0.01]
  - [16, 10, 2.9608120075443076, 3.480183428058596, 0, 1600, 8, 6, 20, 0]
  - [17, 10, 3.3088994713169417, 3.7244408592424065, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 3.051863453067917, 3.448934603843156, 0, 1800, 8, 6, 20, 0]
  - [19, 10, 2.8534917386470164, 3.5701998121021195, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 2.1044079617374045, 3.097058841457425, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.555896354123646, 3.042727963797238, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 2.6416209431045274, 2.9418922364004128, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 2.88084092164553, 3.1899301145242296, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.895491093162598, 3.2031940934118968, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 2.607338286750479, 3.2478181589630655, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 2.6911967021535474, 2.884785481943106, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 2.667090916224787, 2.9183989923755123, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 2.5090609275771367, 2.9108903017683465, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.6664520183986182, 3.1498656084528993, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 2.877060858034192, 2.989552439484791, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 2.586260837328595, 3.0443751152782688, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 3.388051697940412, 3.19775787973216, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 3.0529521875899923, 3.0296815333364773, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 2.879819707760142, 3.175797041415686, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 2.898514921554792, 3.414193674051498, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.837498329209296, 3.0641536309834656, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 2.8347756681165657, 3.202660784238709, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 3.380443190785879, 3.2402304265839197, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 2.6978462060945003, 3.1494501880136, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 3.1242739001732502, 3.243768586926859, 0, 4000, 10, 6, 20, 0]
  - [41, 10, 3.3007419449037014, 3.39416770023811, 0, 4100, 11, 6, 20, 0]
  - [42, 10, 3.0958900465421935, 3.3517264252148267, 0, 4200, 12, 6, 20, 0]
  - [43, 10, 3.389983788991833, 3.4150753684661166, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 2.9089750835883246, 3.1866161196493215, 0, 4400, 10, 6, 20, 0]
  - [45, 10, 3.125051926047003, 3.462267549884487, 0, 4500, 9, 6, 20, 0]
  - [46, 10, 3.134498137842997, 3.5144994284376168, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.702151309249241, 3.39790590518494, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 2.7226154790386925, 3.27733722229136, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 2.4349011961852978, 3.2056229994050196, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 4.140389722702626, 3.784042357512357, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 3.818887432492799, 3.6615604299442497, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 3.883465573745698, 3.82075132345157, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 3.200569358690054, 3.7136620168336463, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 2.9722407913208677, 3.43087888603795, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 3.2187044890706558, 3.5330018987826577, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 2.8843796515811113, 3.319854678621287, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 2.935781331220335, 3.271132446999052, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 3.1414852471485983, 3.487646970930927, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 3.4950093020999393, 3.7208006053560876, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 3.00431173284539, 3.2786135004432113, 0, 6000, 7, 6, 20.01, 0.01]
  - [61, 10, 3.538678738730108, 3.7537422294639953, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 3.2885003427671493, 3.7651846785963095, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 3.5149283197675625, 3.8573800231951294, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 3.213855925191759, 3.2926569312621465, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 2.9628749643205743, 3.542540956869257, 0, 6500, 5, 6, 20, 0]
  - [66, 10, 3.6286801260658526, 3.6148840986536293, 0, 6600, 5, 6, 20, 0]
  - [67, 10, 3.116990737071678, 3.5448145552067762, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 2.8097522737301492, 3.483790666703705, 0, 6800, 5, 6, 20, 0]
  - [69, 10, 2.9704414772205854, 3.6571336663771628, 0, 6900, 3, 6, 20, 0]
  - [70, 10, 3.299383711375866, 3.681795583886095, 0, 7000, 3, 6, 20, 0]
  - [71, 10, 3.8504721421495973, 3.915765502941969, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 3.0826010851868495, 3.4052344007209636, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 3.0013778538669813, 3.3625078810252753, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 3.1553181967330604, 3.1806644998681346, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 3.052263870635887, 3.5664016248821375, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.5810346354232423, 3.3652970962943023, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 3.4486221607679504, 3.6364890199205835, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 3.186058401038488, 3.4492178329261343, 0, 7800, 14, 6, 20, 0]
  - [79, 10, 3.86178845653437, 3.6424496259786103, 0, 7900, 13, 6, 20, 0]
  - [80, 10, 3.1237517271376536, 3.6504219601626358, 0, 8000, 12, 6, 20, 0]
  - [81, 10, 3.728521016070864, 3.7131516047881035, 0, 8100, 11, 6, 20, 0]
  - [82, 10, 3.0181173155097265, 3.5725366333407784, 0, 8200, 11, 6, 20.01, 0.01]
  - [83, 10, 3.747052057604015, 3.715371914435895, 0, 8300, 12, 6, 20, 0]
  - [84, 10, 3.1872725014021572, 3.6925665202134756, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 3.7081208098048806, 3.7563186857146866, 0, 8500, 14, 6, 20, 0]
  - [86, 10, 4.417890680836814, 4.11720447927304, 0, 8600, 12, 6, 20, 0]
  - [87, 10, 4.011281934525809, 4.007754951998883, 0, 8700, 13, 6, 20, 0]
  - [88, 10, 3.49709837039441, 3.6872276863893987, 0, 8800, 13, 6, 20, 0]
  - [89, 10, 4.106457765164364, 3.7157783125835673, 0, 8900, 14, 6, 20, 0]
  - [90, 10, 3.5869661733151177, 3.7227092110647635, 0, 9000, 16, 6, 20, 0]
  - [91, 10, 3.4557457380605983, 3.806596980384409, 0, 9100, 15, 6, 20, 0]
  - [92, 10, 3.7166646463856803, 3.8165047664549694, 0, 9200, 13, 6, 20, 0]
  - [93, 10, 4.16154147922413, 3.6307511562068506, 0, 9300, 12, 6, 20, 0]
  - [94, 10, 4.279338176135791, 4.0284118075460915, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 3.6037004018352814, 3.615008751367829, 0, 9500, 11, 6, 20, 0]
  - [96, 10, 2.9821157134868246, 3.4800112557014216, 0, 9600, 13, 6, 20, 0]
  - [97, 10, 3.857229962436839, 3.726177420520434, 0, 9700, 11, 6, 20, 0]
  - [98, 10, 3.664708788198088, 3.593544646840958, 0, 9800, 12, 6, 20.01, 0.01]
  - [99, 10, 3.6088721470901435, 3.5757176839055265, 0, 9900, 11, 6, 20, 0]
# checksum fnv1a64 83acfe3ce6a76bbc
