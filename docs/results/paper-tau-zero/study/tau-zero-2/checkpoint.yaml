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

rng: 13157578200088948011 4275424304842435850 3486741641982549416 18251726921227962035 4709863261804211324 5801348477385833004 13997550070453299645 8658185450440787925 10176167447798681149 15187882514024623220 3609695804364245515 17256754247764615608 17800670377145333814 6722074827674646419 1665574727001609974 2991456885845126113 12699636880825631930 13572812481662820498 6010519951941926821 16067260264751274119 12375924017067547865 5395470960770448353 9945320793937718199 3579559866024173331 3818112022373148123 14382105348698955073 16170384439029437688 4067315094115097801 10224532925277599401 10428691572909550458 16213470060993962475 13984794119456033978 5448054216199883124 548301830426366906 1462922480298632722 4807219261571251748 16174127093603631815 14885088695645680885 8835438416012446524 4789033015811814900 17880494185854102307 1885006615127938500 17872010653353058977 4547194551088456944 12425180454984454851 15363587544270070236 14350074550662916614 13800604288142899718 8517147920889564851 11195299032058082715 8962190360372140179 11238732859388541744 5714205127411976910 4575742558940064522 5091440637477058757 10058090818432729638 1948715881298844656 524757402708488157 7893603273062389874 18052010062132392890 6484541802089073744 1895808514132856537 614704958331940183 1207948929616323608 17024597927750540193 3190898969848440046 14968259520354559096 327053530792666665 6750357037255966604 3286891513365476357 8313379270005114219 2149177987556970434 6470094949380401691 5216682897202558113 10114667440945224425 11951625932368617793 1773591019715581521 10692388400778068897 12697071708244449688 13539382364510867242 15825316665435784834 9173972737318231471 8337492883028556949 8956420718583072611 6134899741751749660 503913497563042868 8125012072823377747 15868538660238914598 4127334832431376914 10736936458629480970 8308093905964525990 11614870600997232959 2126087078329054892 18302660762932980881 8556912003912401237 17149445241493039944 8422017746219698325 10823156356319041494 5905939467811747413 13244082901531560121 2788476663810836248 339065269249164367 15729861387913959099 12153275694175567235 11198161177636471239 15784897801316067880 8024265166987137224 512707485542878016 517497927485588480 6558306801452418408 14336480657814463980 1847777225171351145 553404466814330580 16450541061077048454 3946148114657624792 10293206822447640908 3446446733066691227 4073575203193056398 7409860541869303991 10020286026650603416 10465627903832412559 5947036691253001835 3181188857883293584 1331714577635011055 13211160669155559876 7982478467225853021 5827603511711914858 6014536781488943398 463327900109886963 12113346055453426815 17939416359604651717 14204104180585922817 10663862024369284371 6508402198350994201 2378746381044996001 16713158952545898727 17909348991570121145 17702962390967196747 17732440411698946270 9892783622978062506 12537428807020543513 12522244192893529254 3454833044309269447 16249356703767463892 7724899787458195962 12352516291191397784 5888438439538409359 11890778848400146924 630943039731934972 1824988741874725409 5397084932315783379 4353526490733364784 17721384122513155692 3116483048765677768 4546826973919727763 17321012888261047478 16568890359745079628 8363247718829478904 8677660925866525534 13670126253944646578 2310463591154541551 12246514863305906818 197110045951080937 13693094965314798534 15765895915011768244 320302001641830742 5102143184793323592 8907740941952277239 3958628098986677387 11597694244730410710 9234797517333058591 6897382108518946175 7864213760261533963 17495335962402734396 3138710038739585667 670723214672269084 10556658684894809314 12611059423110779416 3158210415679370648 8290409219060415478 1553923192569421400 5649291065472615837 11587628496136614556 11786297090194698261 7967899779431535634 16203848793286430044 4356404421363766352 17348158563101112916 7495418058085125670 4223893263469695632 16847239240400011426 11888265905867331568 6709430941516696298 729986888335936602 16540643484449135119 17304538064502256186 13052217548085502664 1721407255427615136 4724856934760017182 13588893431362733978 11923388104194390067 12133982655980778975 1057980023848576202 11285474801653439336 7920357792865900521 1757449997338413767 3666038952325906596 16493766500582942476 15808904055296380899 11799003854769230094 10576626405831536615 13657746043397392492 4605019386557323674 17890929401645048855 7665010372527870874 16844431855253721085 16791541251954779484 662361903339351620 17375348193833711605 5766441510412777053 4126535160087584225 14243012881233693784 11650269377046957683 16097437962005576272 11555054667981728943 14679704914761072342 13350627960474849993 9309794826353204524 13368151747030717481 15219901522612025353 17363793293188570945 8450442135688453146 5623013925979904249 11246963133853004123 16091533811834594058 10038432862450102698 3444793727603830068 15960106372008037414 17638865699851811421 8939084926115837192 10879166103960579073 1948683265308055694 3736896272642371183 5892681755237553061 11868008818066967084 7660084975143214556 2441919536813677537 12593757294268555460 9146990264601369305 4356374559979279398 14041114310009036056 5839603575843735587 14812436328876804648 9889795973509459550 13055105509791778117 6566402487222850774 12536608862276500886 11283804225739090099 10341580789935471070 16385970073265104210 1309099280466440738 5095839378002734092 9527285699212244507 12655843718534692990 564449643237587449 10781797751363202198 12492653772173917659 6957098788650372271 18367657124052350943 8796552883926088966 16381185637538045768 10535813933603492248 5413367327445373548 8826923647550955934 2369414047722806181 12125604338497137978 13665727308500503078 439596134414800762 11017320491061346067 1523195808597527438 17428410032750249587 16740842073666632440 16563468275408076609 15928052044596431760 16527156093439489826 3822138981631132330 7327750739790040075 14514452511123192269 577342373067137507 17803338605979732895 10583382150449960516 16619890725636442719 4486612421282573619 13058701643966361091 9675596500615199571 13317866571601375051 16947555739076597698 14634734398231420334 7399592426938018414 2774472844394863889 5114136639509263233 9302331553764275615 3723335070914459752 13449976232368046465 6359291649568086405 5445859933140129586 17043081912843930987 1878307768032327966 1221976293046499174 11220332092105274361 11362320896868649361 8073604615770864586 17
next_genome_id: 10100
next_species_id: 133
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 8, 21], [10, 8, 23], [11, 6, 25], [12, 7, 27], [13, 7, 29]]
  splits: [[1, 8, 10], [2, 7, 13], [3, 6, 11], [3, 8, 9], [4, 7, 12]]
genomes:
  - id: 10000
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
  - id: 10001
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
      - {innovation: 1, source: 1, target: 5, weight: -0.14761201689810408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2058407147459063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5794663653741123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2812911219790755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06663604353304953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.016551297244874252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48502141543413674, enabled: true}
  - id: 10002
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
      - {innovation: 1, source: 1, target: 5, weight: 0.39590061188959136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1912655995877164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0210466233067481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2771190053484028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11818307279887663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3427651486806581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3336813292512546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.993848277866982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13919165270752495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42896395067164356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3105540581665531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1329302461346074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.350979813124399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.269285971185418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9982909732566356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4762144271560771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1771755750862773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4183561156198692, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 10004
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
      - {innovation: 1, source: 1, target: 5, weight: 0.47911576046308946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.01099234326766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03373434936879949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29999942672099755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37663937069136977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8106456394786269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8008638841244273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3042831499584095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4159097720815657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0248529802477897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08389192607292784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38205083730746014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.399472776582998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20096450479124062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8069702375142076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6599096749076674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.025722043045744214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30593951914441603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7762807329826664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8224790728109592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7649350238388808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 10007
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
      - {innovation: 1, source: 1, target: 5, weight: -0.17217989033902856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3336813292512546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.184774168176333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.315870340221947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42896395067164356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3297223738349901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13241872611473615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.350979813124399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3335473139446271, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5730409932937361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3098927284137254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.018164981734137914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19274816109862813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12578093070249124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8967408437209794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.025722043045744214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30593951914441603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8786508005506987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7898067476177177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2609369103378718, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.191867273521793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.016247484281104008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4630421516796983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5180321262279136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30593951914441603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34368154878040336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.515231520145828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8106456394786269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0709986090884909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 10010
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
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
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
      - {innovation: 5, source: 0, target: 6, weight: -0.16891476470608144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06999435469078574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6182574599689343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.713176982901849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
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
      - {innovation: 9, source: 4, target: 6, weight: 0.8095619666009434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7093135530642454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4306166084452517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9562569917971415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3390454311571056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49648540728266044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5543263436000703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7800823400757473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 10013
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
      - {innovation: 2, source: 2, target: 5, weight: -0.9987610922200427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3798017153813982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6127799877337585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4031657807061815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5634731921434886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5863638356965986, enabled: true}
  - id: 10014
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
      - {innovation: 5, source: 0, target: 6, weight: -0.46824439149317515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06508232226246151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8197335748257315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3994988380106337, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41411014120762746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.79685088654041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6697845882994633, enabled: true}
  - id: 10015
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
      - {innovation: 5, source: 0, target: 6, weight: -0.4660539034905435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.013825703431351588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.326311653222031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.713176982901849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6536688550239027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0647719697973246, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7811971735643035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.290839416097991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.049861610733911294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0696436934082314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011633668578847206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005333903796769013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8277458133572104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8566664198780689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8226230539868497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8960187982368315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0666464628407738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.821983982943276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7800823400757473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9004256269916304, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.074910349322121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2228447104302959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5947315827772788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03726504086580533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3243533330598818, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.145079492620177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11602933283706285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.543646578285398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3135022470926971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2805687976709963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 10018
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
      - {innovation: 1, source: 1, target: 5, weight: 3.172415144562093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7677173862508817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3918629600313177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.713176982901849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6463134112469343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.547119524060992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7811971735643035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9714241803543842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6067063218595067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48522581974815776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7311379177910524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0851460320005909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3368205903734833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 10020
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
      - {innovation: 2, source: 2, target: 5, weight: -0.290839416097991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.298131689048682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9772718282990567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21774295163140645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3273310984105129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 10021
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
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080636292652663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5232824884811942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.861696462324738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3312380928213792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3489951503807592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4577981328030436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0308157586493771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3305563972737744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2539208978761742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07007743098904645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6262785046548947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.216581853161507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4132870041294296, enabled: true}
  - id: 10023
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6715189786928956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5153489524566879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.861696462324738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13719946080348966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3489951503807592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.273270329559773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2387447612353268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.782540968770282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.563270237822752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2539208978761742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7739023929296074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8764618014839922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2357118401397358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6262785046548947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22134959122233044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3441292843481, enabled: true}
  - id: 10024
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5475512991641023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20879497225979649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3993615239421747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.990190304735033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13719946080348966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08017277684708302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2232372908668454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2387447612353268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6179900580664697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4742665120741665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37362406812792925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4244929459185265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2357118401397358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22134959122233044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4178562092133853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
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
      - {innovation: 3, source: 3, target: 5, weight: 6.568762070049592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7998526667015409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3312380928213792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06601233429537728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4048995836644584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0308157586493771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.324424161376235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5389270722098383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2539208978761742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07007743098904645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0316995225816998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.216581853161507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5182029551227314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2443055549816893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3312380928213792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15983661527094645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2232372908668454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2387447612353268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.324424161376235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38872588355066484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8764618014839922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07007743098904645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6262785046548947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22134959122233044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3773228505252821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 10027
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
      - {innovation: 4, source: 4, target: 5, weight: 2.1473837154024884, enabled: true}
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
  - id: 10028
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8109415217686632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21701986067965295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31971667877529253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3001097796059482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2785848411398426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05396012221755986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.604519855256941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424507092540467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8171044032838608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7576802953088908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9807990045561323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19688642432972991, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6076052557703548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5022549068961903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0717353347385283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5475512991641023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20879497225979649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5195319181257212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13719946080348966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04276905578100433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46551481189920774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2387447612353268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04573703873203416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4484976168184953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37362406812792925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8764618014839922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2357118401397358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8307899796573033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 10030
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8980112464344099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.70355366290442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.861696462324738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3312380928213792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5876767148724722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1534653047227326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0308157586493771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.759595999347303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2539208978761742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07007743098904645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6262785046548947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5295629090071411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 10031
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
  - id: 10032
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
      - {id: 8, kind: output, activation: gaussian}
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
      - {innovation: 11, source: 1, target: 7, weight: 0.5924814865210027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3424660619062334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0087085556757713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5363545032274027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5610117537980428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4719555541189363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3903421725060645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.83018688105892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022029339369493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35041054366027047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.950122534115274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6229207883625576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.206977281473774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.432129352832173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9288865510747262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.436915235017442, enabled: true}
  - id: 10035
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6539530329252752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.592159720775316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8396451500507713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2800155376082878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.832881054512272, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3213584793905519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1245189992607383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9115818583009915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.953017943493621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5533049035252136, enabled: true}
  - id: 10036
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
      - {innovation: 9, source: 4, target: 6, weight: -4.715328999239709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3424660619062334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.64682149205236, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4174849660694506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7529130182624275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0483360542066866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.592159720775316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.858202791762246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48127866852293844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41819043282073753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5659441686598929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3424660619062334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1134289474182963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0480116292318602, enabled: true}
  - id: 10038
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
      - {innovation: 3, source: 3, target: 5, weight: 4.11678741096505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0483360542066866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.592159720775316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.610680033980836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.858202791762246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3161546058937075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3424660619062334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1366974771148581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 10039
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
      - {innovation: 5, source: 0, target: 6, weight: -0.5637446586859222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.232686933560077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7424820257948226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.858202791762246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6045033996790578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1870733612084382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.365147406353812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 10040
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7109764122971756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8748469341584606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 10041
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
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5524380512568883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7099699438097389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2846218669345166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15572662219670053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40938292095924245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.490652280497749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3882076491011495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.599387569820133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6010600795605101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1496266813254485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.164961244318482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6087237176393422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2469350277522626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1305019829276025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4550870479501229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1361606757347398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6795662545667509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0074731425753058, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.383434796596474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3260991236145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8382559807299133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7342911879515861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.189871088544413, enabled: true}
  - id: 10044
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5524380512568883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28675360093924257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2846218669345166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15572662219670053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1857133934262407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.454337534200493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.335275455053411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.599387569820133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03850661797413424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6746438597361508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3558237604095116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6087237176393422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2469350277522626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08240261750195119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1715594430562808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3615884562982725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20938571488122976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0214446734140106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3260991236145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5232693954347308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 10046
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
      - {innovation: 0, source: 0, target: 5, weight: 1.166204527002991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5524380512568883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08127909456202631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2846218669345166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.852993578011147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1857133934262407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.335275455053411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9968653678281348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.599387569820133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6010600795605101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 10047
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
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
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
      - {innovation: 7, source: 2, target: 6, weight: 0.5626620439211556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4007199514668153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.311835509852973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.002964005178403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.77256976706747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3879300209307333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1543420321157218, enabled: true}
  - id: 10049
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16831198207605863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5023906005058547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.282242509664113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5136420822970589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3922248276139375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5986194527378741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2793665543054447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.427291801014253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5289592811064313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1857511564020906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6275473490089745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15967957285344714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4805154892208885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6627205486247063, enabled: true}
  - id: 10050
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
      - {innovation: 8, source: 3, target: 6, weight: -0.6395124449806361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9387803765360493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5937739837773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.311835509852973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5210909995334825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5140859781306126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3879300209307333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1543420321157218, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5299585261175817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4957181900097239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.47942620413892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4711699809117296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8371499046061501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37145063758282015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.5299803522284643, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08829514795847115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8598557161222936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.038438221591816736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7839023898214177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1543420321157218, enabled: true}
  - id: 10052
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
      - {innovation: 8, source: 3, target: 6, weight: -1.4189691853617086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15376280781664026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.411875448392076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8939438437931164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7980038617995432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5836454822759066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5577526199241707, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9850620100574862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6340348381906913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5465045326481601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37145063758282015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.062891949968951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3968650656404736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1554326225558027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23566481643895823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8918023908691883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2286149489450147, enabled: true}
  - id: 10054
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5023906005058547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4727738044168792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8371499046061501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37145063758282015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6969783566357013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37314772830245846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.423793423819485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6569657471927514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6870726818816975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15967957285344714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5577526199241707, enabled: true}
  - id: 10055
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
      - {innovation: 1, source: 1, target: 5, weight: 0.4822038295854198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.221706347332201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19063057025041164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.637434820453682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8371499046061501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3922248276139375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681457667340292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2974872100973338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.98618541277724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08204706927768546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37747426721624305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6205056325502565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22795793545641574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15967957285344714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0829087773986108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5577526199241707, enabled: true}
  - id: 10056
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
  - id: 10057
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
      - {innovation: 4, source: 4, target: 5, weight: 0.6366992676958987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13905999703099065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5751250736516247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2608248937925333, enabled: true}
  - id: 10058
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8833740357158791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2352343845658607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.597159052456216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02838170664377465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49665990500440954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.228680751770506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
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
      - {innovation: 4, source: 4, target: 5, weight: 0.43101219356999154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3835951880300126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0297531932064183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4775593876667603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8894547929287713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669242103471121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5848684831640791, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.138277072267059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03287545038790829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3288337456537471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1553136657937115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545321870550279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4923220402134603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.867272260843398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8904010459495546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5537697490074973, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5913205452277177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.138277072267059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38652978323002735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0017184287943706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3053627076750778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3288337456537471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589995958726103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7340078982736629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545321870550279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.017622573077664683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.281912531029994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.980094833352238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7408628672187388, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4587310576224701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.501536241394991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7265098726219062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10062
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
      - {innovation: 2, source: 2, target: 5, weight: -0.5519427801730457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.84818113589851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5379759119208383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7340078982736629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545321870550279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7745733738660873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1818629621890795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.980094833352238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.228680751770506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.09559163312727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10063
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
      - {innovation: 1, source: 1, target: 5, weight: -1.8140347003285207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.282501214207925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39686572920904056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545321870550279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0073869103560696425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.4390580445132235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.228680751770506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5360686406796313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10064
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5594122059756312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.138277072267059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09815485607850194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7168682305603914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4484977238299268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20719040520059362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9429106227862788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.09559163312727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.163245715291499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10065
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
      - {innovation: 3, source: 3, target: 5, weight: 3.997810652303214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.595231155699826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.009472385887965618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44951152735677946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.228680751770506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4359194281107577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10066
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
  - id: 10067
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
      - {innovation: 1, source: 1, target: 5, weight: 1.7220733392177192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.68555056973925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6001913487605336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9085108722790314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0708558370194759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.313575507115098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7297018984712572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8140433702596759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0845756450836124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.006031700510559901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37718970632781, enabled: true}
  - id: 10068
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
      - {innovation: 5, source: 0, target: 6, weight: -1.6209811218219479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2373076190683157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3364243525494901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.292309174882079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7297018984712572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9341818064452956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4856372320749054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9378102878814724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.006031700510559901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37718970632781, enabled: true}
  - id: 10069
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
      - {innovation: 0, source: 0, target: 5, weight: 2.0053923601428862, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1482815658074652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.456929231844252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6807972600988503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7951998566701425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0709782624860633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.313575507115098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2342916575593519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2751218464356944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.396727190916367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8270009152074953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5800807492341838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1697171020516962, enabled: true}
  - id: 10070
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
      - {innovation: 1, source: 1, target: 5, weight: 0.5972877010934545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1753072824017652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.178846497169125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7805526195960953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.763885313538407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0709782624860633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2342916575593519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.682249312680619, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1697171020516962, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39146489919261673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9790129892825166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6206882828123366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43509863103380386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3525995651618741, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2282268913480856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16149246670719858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7297018984712572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.645405429676996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2488186302964794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8270009152074953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.006031700510559901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37718970632781, enabled: true}
  - id: 10072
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
      - {innovation: 0, source: 0, target: 5, weight: 2.477371977597116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.238496277576155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9790129892825166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2107755742397348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.598718015102955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0708558370194759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.313575507115098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7428044347672889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4856372320749054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8253213781712395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8270009152074953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.006031700510559901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0922202814265047, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.813924709916395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9688988486521586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.360526115032615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48443134878939476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7022588521709503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0787850655908644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0708558370194759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0709782624860633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7297018984712572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4856372320749054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.006031700510559901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37718970632781, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.16552733166004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7832954003266095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5917594471257948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.636174634654272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3285307948561081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29714670327356074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7516122868021701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510404436123998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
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
      - {innovation: 1, source: 1, target: 5, weight: 0.02636426204574127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45524662391859433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8872734167252199, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.022548283221948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18189972960949674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7870515475590905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.370456888168926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5450076277935487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.941954883775401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.029142384341268146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4140154490229058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.489881783919915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12307272146986725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6593280397917356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30301994716403774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7165431548584347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29612849214849035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.219015301909837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10077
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
      - {innovation: 0, source: 0, target: 5, weight: 3.2835685564361774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7832954003266095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.377888588901215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7344747928371886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6401883766183194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29714670327356074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7516122868021701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5450076277935487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8565541649946649, enabled: true}
  - id: 10078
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
      - {innovation: 2, source: 2, target: 5, weight: -1.0474478659946007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2216402186275952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9270676403394995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1909938384415566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7516122868021701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5450076277935487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.16552733166004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7832954003266095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0750593773576589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7048827786365988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5949469574915393, enabled: true}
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
      - {innovation: 18, source: 3, target: 8, weight: -2.850443389202748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10080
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
      - {innovation: 8, source: 3, target: 6, weight: 0.871145430229497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29714670327356074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6911803347305137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5450076277935487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10081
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
      - {innovation: 2, source: 2, target: 5, weight: -0.1496851808506634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4207448132052665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.62057084867458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4140742129462988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1962862391773097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26389392395033556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7227446096036061, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6234108033319361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05605752531187069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 10082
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
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.152280650626086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.894726924476919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3883364582921548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7949724613050793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09786363880897075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.202671503687286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2790458206510813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25806953596142623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9158947851501185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8341447249745415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05906171152423938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.515398838122106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1361849793603946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 10084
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
      - {innovation: 3, source: 3, target: 5, weight: 3.063897169768232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7941682542451245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1610180296800396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7259874692151709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.824176468826364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.746983656799965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2790458206510813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.220966676276231, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4506501960551835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9042845778175899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06110055998680397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.515398838122106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018834268316263586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 10085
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
      - {innovation: 2, source: 2, target: 5, weight: 0.4313094409416449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7941682542451245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.053172915089011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09786363880897075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14256331240904954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9292238215518458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6643039907030551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06110055998680397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8214547402139988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.800549711031165, enabled: true}
  - id: 10086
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
      - {innovation: 4, source: 4, target: 5, weight: -1.936626946506911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3883364582921548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8862401813531375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.634776628327335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7063022546688424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11229757414378899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8341447249745415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.01173544676873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.515398838122106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27629293702659286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4953599228478183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8110854649103383, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6328545107790141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09786363880897075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.976264369821314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2790458206510813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32134288932967875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9158947851501185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9590748794241992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06110055998680397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8214547402139988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1361849793603946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 10088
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
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01602832907840379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8066108074789264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.202671503687286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2790458206510813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4788659199644787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6643039907030551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.01173544676873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2795007591201406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5603484010273536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1361849793603946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4814929545574436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7941682542451245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3883364582921548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.712840349857085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9966622085943648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1839547411565037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10730900334371885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5835043349340662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6705765847815078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 10090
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
      - {innovation: 1, source: 1, target: 5, weight: 0.5411016343146478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.171981163252717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45353924202615103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5505821399187987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4600326766209827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17095568600728656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7966281260783412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.555409293160672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8874186609357111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10091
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
      - {innovation: 0, source: 0, target: 5, weight: -0.11971939559322953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4417291465497106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7848583135041938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.586822268517667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07325455771006398, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.020170738649222586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7966281260783412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.175347897483316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.908578596732311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.555409293160672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6418550087690926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.405894256607281, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9876377624501171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4417291465497106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5597569936615687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2372621278813445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5505821399187987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07742604874923109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49651247902856604, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4450831342774204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.849595107321297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5293434236250805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1203844172482427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6813904002846166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0251418629601636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10093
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
      - {innovation: 0, source: 0, target: 5, weight: -0.23330795145757993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.025380423143872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16346944376842565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.536763602921229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6901585821999798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5596734995287878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6418550087690926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2520085621423493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9272942183061297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7235959627044228, enabled: true}
  - id: 10094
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
      - {innovation: 1, source: 1, target: 5, weight: -0.9979056505107953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2702255738832987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.468407828362913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24493958016181394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7966281260783412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.555409293160672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6418550087690926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2450345086898171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33422775362777707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4306096577564684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6699401157736378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5847422806446714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7966281260783412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.904945164760888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.555409293160672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39431994395097414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2977479615088766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4417291465497106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.594798241582281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3764287416440337, enabled: true}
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
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06343831735794254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6765830792235936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5464866228728282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5435107075270583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8456654867260478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.021975445962706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.84903635094423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15229337167482315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6690130890509618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5947875159461705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06343831735794254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6765830792235936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5464866228728282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5927125345250901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.283090347049314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5199411784570702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.84903635094423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6755099487309877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.188459443757166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6690130890509618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5947875159461705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0443906663102145, enabled: true}
  - id: 10099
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
      - {innovation: 1, source: 1, target: 5, weight: -0.1080281267731757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7428711539774459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5464866228728282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.905587258611065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.021975445962706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.84903635094423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6531481295325505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6690130890509618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5947875159461705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9641471039050407, enabled: true}
species:
  - id: 19
    best_fitness: 10
    last_improved: 27
    created: 10
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009]
    representative:
      id: 9902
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
  - id: 99
    best_fitness: 10
    last_improved: 91
    created: 75
    members: [10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081]
    representative:
      id: 9918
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
  - id: 110
    best_fitness: 10
    last_improved: 88
    created: 82
    members: [10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030]
    representative:
      id: 9934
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
  - id: 111
    best_fitness: 9.701990395002735
    last_improved: 88
    created: 83
    members: [10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10085, 10087, 10088]
    representative:
      id: 9941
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
  - id: 116
    best_fitness: 10
    last_improved: 96
    created: 86
    members: [10041, 10042, 10043, 10044, 10045, 10046]
    representative:
      id: 9950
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
  - id: 119
    best_fitness: 10
    last_improved: 88
    created: 86
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055]
    representative:
      id: 9960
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
  - id: 120
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10090, 10091, 10092, 10093, 10094, 10095, 10096]
    representative:
      id: 9976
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
  - id: 121
    best_fitness: 9.943291698102222
    last_improved: 96
    created: 88
    members: [10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073]
    representative:
      id: 9989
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
  - id: 128
    best_fitness: 6.61448547617807
    last_improved: 99
    created: 97
    members: [10082, 10083, 10089, 10097]
    representative:
      id: 9942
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
  - id: 132
    best_fitness: 1.140293314668464
    last_improved: 99
    created: 99
    members: [10084, 10086, 10098, 10099]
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
  - [99, 10, 3.4424441707645794, 3.6580538676592895, 0, 9900, 12, 6, 20, 0]
# checksum fnv1a64 3721bffc505a8abc
