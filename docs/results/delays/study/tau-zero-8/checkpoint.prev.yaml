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

rng: 8188209738242858038 4261635791617113677 13124576466668199406 10285405119368999820 10435835436150213441 15599564512067618200 919410121872063599 16952274149651806499 716649293265497518 1625533137572184748 13214131372887368622 3304816108829051657 14687309066655890085 15950033296748932060 7580622183479676922 9373087117220653883 5312308265876873347 13980697963175175682 14465462438975457294 14326087841593023698 6298417654573390059 353927119336385755 13838257972688408052 576583076670390312 15030986763017351781 11248370284191561347 15259863160784846260 16999161626493926916 15727324698770380958 9064666488650477697 11178637631824413502 6634391940780753567 10558181613034645895 1471131036377095742 433090021949808126 9764963273684529952 13813519642417984882 18028871754857614350 3190835378402867186 2158856016197698114 6482825307136134349 18105820606949903068 12246581448302728720 12823151679370932901 3572499750177633785 12607624477611984233 13563298446524579658 1511182964879176593 12448538059039850176 10245878901008513263 13319286182521912628 189493423924225310 8906023846352820261 2357322104646054470 8729163025022484420 4728239651497025732 8701593714153713462 16496396440760880720 10941724933442936730 14111200546519342863 767569030812459271 768756869276466358 11324276334628509916 4362650968042734599 10475893739250098440 6484938303645310837 626566492137406086 17186213748351227883 15898522755539764286 11538643940218472584 15947979324382313985 11836760456827230179 4549194385648689781 2696839747803233629 4414799340571023016 5803669519371967111 11450597522405586770 1205904761378433605 15589237725217561875 12080462835974349701 2244924228316015762 18180726936409200151 2546953477304669058 5428596798248210509 5284470038492297617 4476956070093598733 1140549245766847784 9826457900086083677 14131149029036427087 3095381756441511393 4264105112832905615 3059704484395343283 7365872838196011923 14897631800253523815 6534752103086901 2054053576879755566 7147367724274652318 8329212575567070025 14175136520175639743 14120491462342798668 4600920902292634859 5057948011041888944 16994415311212258136 2240543595595987026 15240641111026714501 18088409751364843514 4311519856493674431 17855642948992904404 14462215328135632204 13015432235746645223 16436218313160824740 8815970655277816589 3516174571843327048 15237958868619543134 18078246770899429853 12012103075051901695 2054452375292610316 16589361594375853260 5858942316347401526 17857334073282639591 13284576636758672728 8781820459598764555 1611971469553918291 15245367523943074908 8140882360139838371 11353804834314506329 6523891953266850702 14773330343696581871 10691162478672243022 12123912211685376795 15280065050407530161 14594453707061212900 15833053851836417144 9983284262826793635 15678549341495393419 12495671108772394780 4701796688629156928 13716302514588052369 6301024581434131824 7228350180778235079 3681119849818880165 11545983240395433123 3657103127494298487 12178322441570718324 3219702625973166174 18115284500013104318 10897764312716484001 5009637059153341956 4068587001695423356 5541664637578994283 16860219425044037886 11028745252869258258 53141388460900059 15221758359850014546 8300163815740429027 3616114160761063787 174826112421303216 8423096379898161448 12045511387258662756 16707703068240215497 18158814257179310693 10790007230590046087 9573123986160184468 9689918786967755144 7496853966398047998 17526287888288403842 13981881893795252637 4314434544873321739 892336737797516814 11650578980086347114 17955225486648744975 5001476950247739694 11853276086409080285 12917144989720927327 17177834145574929592 15084288717767509792 1840717796019291111 11258838164301358341 3569535670688404060 15027099639386611737 6423293812625824995 9802784578651616303 9210011146358970995 6757081738989455951 6767254450618596007 6494461701952351974 16345769566334713891 3871439570907648922 5419986148220487105 5327980382538145364 10410351821533505102 2065053922719339933 10270655614366348107 17315994225397748439 12673200066469711330 643496463099667796 14161822266476977500 4357648204003681650 13875228281379261918 16845552665818371910 13142646113199044411 8331035255087773203 2903697815527347856 18097989831836080189 15685150266670457555 3695245653760060057 3048155172051347483 2841385209850132062 15900712879126388764 6553276784921260260 17722432026104987650 6334910328753459366 4883616167434986202 10941861631753415733 8888002204814397345 14885754218733406437 17372273611821145999 4724261136491532146 8218692410760824326 1932452006685909524 13364235388734650779 18232434292355165400 8438416863764962800 12913852804603838254 10470252904006938516 13116522087771147862 17000075955826403777 8222467000641940023 2656023502486254464 1979238373143389702 3895605745864014979 7951221864366895375 1552989425182080362 2671850149904043632 7948055031832354726 11215581078153117459 10055473061093864965 1174508431712362281 5161140790795655549 11017238840409176087 947955853040313771 8554649069859511382 623812980623590645 3358441900180295852 18002189562947958199 5764567523561472219 268599421810120333 6259260018130168811 5920342029154119440 1123338362781128006 13991487272201958607 13471421218948729663 3229840964881043879 12169562080866478833 11586678607843094001 7870228889801665101 3003622112639032256 1416961856706816534 6042446778251777337 2062368465096690148 11336729564641620730 11937459709373473788 5380375424918190466 10502093022009596992 11043730185403045053 16748359822304687584 9086839498428841523 8702909024354988514 4264811423014873802 8925471062658805676 8001353391777632655 18358778189102604054 8752179067941132828 12274887888304127458 4819220855249697156 6465018485991973569 5652281284886078110 10689898017840099188 863006010775274507 16840725875784542582 6928623570727947535 17447278836837371561 10461824170100669099 13620469823143812106 12748946707132158023 10198558815304260388 17947601579262785700 7127703774728398888 7710028328048785449 11718224774044626688 4952769860190336373 12205807690536152118 17771856544826154131 14313631253985682864 9412590477435782301 3029202070290802922 4273333450344717301 12919739692696213246 2702219077920086667 6446934002140042855 5326703378097229886 10393786026804102470 8222634871036233330 2799064609310763780 13370636551560449365 7211152899542671394 3439221823647609495 3185287255185791353 5890333348947895799 4798169592158109707 11044344404256002841 4107258408078559088 32
next_genome_id: 10000
next_species_id: 208
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 8, 29], [14, 6, 31]]
  splits: [[0, 6, 14], [0, 7, 11], [1, 5, 9], [2, 8, 13], [4, 5, 12], [4, 8, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.868441347839351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.312726178678373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6945535115660404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7995533640636593, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1355511727326984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21198827431706202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392246684050068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8251844679829912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4629854835507843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0792179067765963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8640466748612556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33167715699995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0123939063484717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8309658504467383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1459308003274553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6309073159490144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9752408261786957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7201816121736195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5112273553735972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2974634383949837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16718552206999449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.004169625960291, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7090297402351409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3812920777868931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43374832415301356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4456677216971596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19926729566130583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1538042100433974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6118204800050546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996263830084949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6691200243426774, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38516839716120566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.373507969289085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6455120120756608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6961719223998264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09586369921862548, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7747844619673856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6297846727963146, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8157960577960399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3014903820338883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2978492401636252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381525826215852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9642504623594759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1042703184668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7809612386300621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.029316348784953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2347062286349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5190552593473704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8709647684254267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27835493751268037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3703342820732545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7529948283352264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4142173462043885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3344288282200305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6609607684518933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5346703534452496, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4459121693278707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8011645227423518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3366083805276765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7809612386300621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0021798790789966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9415482142929754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04007531592319005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.409496802558388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6351089521981621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4104679932264874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5252067171642856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.440849265887462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04007531592319005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15616563149432283, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5207319069051977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0827035420202844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47015006666141734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45014540886321663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.751759915396576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.577150088861534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0505724020466838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8166195023750289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9722739255030171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.968443320848597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8789317154239082, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07335720682595748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8192860655201989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04007531592319005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.860172898047814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5018964080601367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1824578386952904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.556864726724097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2706318806629646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8281176644810303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9964488687766004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5763443803335537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6326957581752934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.419777236002333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27268789897905643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3791597312697117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.546697143508061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11713137162309478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8702331847409152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.98338802339335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13946743767848083, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6850153686547547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.011371619387197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6118204800050546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5137842194138544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5778412948359715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3466229324833379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9916571752610146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6676112457832859, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2076724892328023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.481074142153967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1909424732850629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4119310184856022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04435120782662927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.104294165852977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07038751579764385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7063511266426494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9178998976226356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.981277411663536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9452782824770914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1836444627360594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3708844018469777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4710134862242825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3006133068804476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8734534650953732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1739394469708622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5446204360352171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11637510240700921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9101250096612292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1909424732850629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8892012018289668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19411998673658415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3065452772989317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8805857054030173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05803317163161559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04479243269488875, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7842835309768712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0613047600111765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3933238067366859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40078793625652814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.628818205956623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7194125585909545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8429469960380443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.780459108296825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4546799972085212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6609607684518933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5346703534452496, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8818717022811011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32100768690435433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5412257682116888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6852869867897144, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.56774754108984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0793298050067115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9452782824770914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4529862981742934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23026298191380856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009760975906037084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4731855490382586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.492961481160583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3726050871626783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8337645915317585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.409496802558388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4145949019204442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1909424732850629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0344361897786802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4116815489858063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4119310184856022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6466027802949994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.26584573969967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15616563149432283, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38357639610383387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3794758032560104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9653013029764901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5726335837555374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5049122062305256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.48597804508025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14424604131096608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3760775939355012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.008662260818106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8880840121075484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026612398860768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22719820084258652, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3021910104689633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8663936208481773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1859567339268553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5275825649512413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4785233731790841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6098649065656856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.00027810568579961226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.490293349604463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1961326738869458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.598139733085238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7880931969066391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.484551343206313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4259595332069694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5547629864957977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9988790538054313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8805857054030173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5346703534452496, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2264584407388033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8077015870229444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3823745651835146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5817108472489418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7869331114273665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3874679456484278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9964595578376132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5854557131693494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.504585868815268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7349319218668393, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.936063527081761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8671877150254075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1678777652758026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31318152245799347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2370535014197084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.180476633524043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8702331847409152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3580098491591825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16276634954205538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.533286202596085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.330974934866272, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.26584573969967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5105783865383289, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4742508417251632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18856013399318428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2734965750453757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9192428138707918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11182839420821222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18673445939734667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5565047423595305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40771327512684696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23943468233682852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1459308003274553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9716261337452695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9669788762301192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7919640383906064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24117547350285953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5384510501708875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6765162168914836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2800302758969853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.911165715113487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7011153938895685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5645115504452398, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28042398350771003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9076027073410948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7680197688450894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8625410991268815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408491280032664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.195005151243663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658508825034084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0309096734757666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4418218762891928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6772824145748244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9587061361788223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6945535115660404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4118943962019828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6212091901402375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5013922386078473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9179488785299039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3145159832407204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9345735758536209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.70337505205654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4113412042020077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658508825034084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.804850632598213, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8741477742176968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7370003811500745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4849650840542508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6123514215767905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.118203275794798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21829516073981736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.286947044965716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4119310184856022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7888046755120869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32832020102863213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1899685108606852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8805857054030173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8269334696870756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5705861460328822, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0613047600111765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8867522861487709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8727084015432777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0802895193108917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25780527577693074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5277069199227171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1706214762711904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5346703534452496, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7871125089231903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592086659605021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8222663172243467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3527296525855756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1430434392773584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1061834398426127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177927323878198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7318880327066264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8916653147067249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.688098693244617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07509232738981719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1447401032545277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2476704387786663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1951598614539067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2782538981758367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4276810104089845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18820318559292562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1831712142855912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5869482020685814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6599173974517591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.120747449430033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2361816987286676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8251844679829912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5405968481654437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07828992174470628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029559595201734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5292085562906697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6380831565946903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7912087651891698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28095544057344973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9387559055627048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1862842080494422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8868527352383566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0943921684562701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7656404234702516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6149202546235681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3117412231399497, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5863368897451418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0123939063484717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7823561408775632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9762511638599998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6256058555908113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3017261327829543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7364901076287578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0113054128581522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2889375659016956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6175066865335572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4355278238939786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.654816727709763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6309073159490144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1557884761889397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7614916114789803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6661788790098717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.743530780680534, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.490490651562191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9762511638599998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8257402718892701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2491852172301789, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.970495731489343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8591353425526203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.343320488519572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.872511611277898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1806879598450175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.369658234408014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3070081106691438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.101727124917399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0131105419457345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6715025929250976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0613047600111765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7248854527489407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1481589786980098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4248535564424318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.3493551992353847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6609607684518933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5156215636242083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7631814293499883, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2861635667819256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7864108044061442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04338305811407964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1859567339268553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.000196273768799049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7063997218839901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3708844018469777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05118544887740086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1739394469708622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140545227599491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.10177405864771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1565138902590077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0709304658616658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.008662260818106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4749166609361637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.040015334387513146, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1599728856489755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1134587524901183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8637653198322948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.22044764867243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658508825034084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07582109860669944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49281670796317456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1749004583379776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36754505183762043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6146712897258135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5892563074385522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0813661870657985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5075307903143023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6367497504685788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.139153480218034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.023100260952979346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.024438598785992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7860692728943124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0100637882396173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6274407540537466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48752477683714823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.48597804508025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4640165371804372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.827168484349263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5907756975263456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4749166609361637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25960627831316985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.977558353176302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.997051885682924, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1005277049562214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.409496802558388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.08606840064994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8702331847409152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4351529432863792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6081409087936982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29240026317212586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.32349668486246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15616563149432283, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1320479615864978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3128165272056505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0478707409919168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3800375607515195, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2990755181273177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2805138950008237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.348007163770358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.872511611277898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6543330350234311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6756690767408385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5224627799904995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.284207468175022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21459318882721312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5735882385537138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1459308003274553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5278053714712254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8171478317651384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5075307903143023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.897951997690953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.536153045597543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1408365098444195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.211472371406772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2072967029647588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339603982345878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9832092015523657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9762511638599998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8772626030528209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.872511611277898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0192295225168655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1019622894618555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3017261327829543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6261927010777959, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 14, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.569096783442574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.432002472443394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9587061361788223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5436816972025369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31562922716399594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16276634954205538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6149202546235681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5396281176491403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42285755031644645, enabled: true}
      - {innovation: 30, source: 0, target: 14, weight: 1, enabled: true}
      - {innovation: 31, source: 14, target: 6, weight: -1.2891210627761944, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11550506194392599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.83103735298848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3147158961978056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.629562121978785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7532872016403882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4859367036058857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23284387300163678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7586227375485911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.441335106405435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.101148791883112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3705330615381865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6309073159490144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.3410079955791527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5175968897947589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1012188860904103, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5558836972874039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40709744402440634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7209219843408963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7015570874240513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8191487867116463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5902692488413945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1763155789118385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5606860294549558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.857278309100654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2634691959474202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5363143999286706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0123939063484717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.006110988490557384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9009041371015691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.563491265409136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5865737690689068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.574356859891287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.098017550180254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8117097354026608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6609607684518933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4287932607528964, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5465727445903867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05671244507174816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.52526693885909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5672190210718583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41848464604264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5858978766529415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.02744448973016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.323767085504352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3344288282200305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25935226638322456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6691200243426774, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5000164518033055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7586227375485911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0794347362856844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.171157196865704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6945535115660404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.619653032894984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.01522968644784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08647242196281049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8257402718892701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20999130822222944, enabled: false}
      - {innovation: 22, source: 4, target: 10, weight: 1, enabled: true}
      - {innovation: 23, source: 10, target: 8, weight: 0.20999130822222944, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9472132271337923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08542711696588279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41848464604264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2501045354819555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4077036817688131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.983898003147846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0123939063484717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0732040577068318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0890243390942012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1459308003274553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.552901275717292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47394932660663835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23091128817252268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5799946414750676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0739448210024936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.409496802558388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1459308003274553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3517705527872363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5854557131693494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7839764762898159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4818536476244804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.26584573969967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15616563149432283, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6088474983624725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40979182553321936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0689897396137527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.572031229004365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.521972737041818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0609186198035121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6051250832232797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8779047773051354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658508825034084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9830467054986538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6568214240233962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4023366079637722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.347968251427922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40917497550722715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7488020605519061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5366077093072064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7384285561975465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6639281131356602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5718740694197049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.155010219665962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.023751805943667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7689477808756708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8540378761396733, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.988957465889278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8781265895923596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8868448318814857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9452782824770914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.175719359635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2199258239804862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.679836747712544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05671244507174816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16562408177194377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41848464604264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.48597804508025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0089519167104766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.001603914717093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8471349308307894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4749166609361637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34784374748769875, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8769258548380144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2207472459355047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0520160916163483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6073042642946969, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.409496802558388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8514851483811462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26535729856141077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714803441362666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8702331847409152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.26584573969967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15616563149432283, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0074481815576504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5558514841396653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9153712464068477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9587061361788223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6484920950747086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0589124448348308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658456294387956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0709890143799403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30806821670860773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0858690698533553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16276634954205538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6149202546235681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.620865615165737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4763902053679143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3535919198182915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.312726178678373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.078798104563831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8805857054030173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39117288961898333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154582364704038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9046008262228656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9519102302611425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0446931444407928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37521029335863765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.409496802558388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7890493270589043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3431495502702766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8702331847409152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7597266260308375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3591540370079709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8770024622042083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.767982694283918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5959005206338769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0660867965523084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.08606840064994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9587061361788223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8873410907485471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6309073159490144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6299800798861241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7089304997647408, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6149202546235681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.180481382616417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.489359816310199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09837900250746351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9094789809820123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2356076965203277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.700380926672352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5082772254424803, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5853131644770386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9587061361788223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7109056304162584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.579121671681983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8478275410311142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16276634954205538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6348637998541453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6149202546235681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8405670671187866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6453208569020803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9388679295928095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7327479656645228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0794347362856844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9213525595609604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.099922356565148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8860541187511848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8009622345216503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5524078922152793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5816370922962341, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7873457248330578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8359464256507207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.803403110184849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7063997218839901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0257698130812127, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.994107657095606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08660224990803023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5186744200825386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7930093055951928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5077916213658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0492343704819744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31573017888886046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4242270601813912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.112636149423304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8660016464140678, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2861635667819256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07038751579764385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7063511266426494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9911619851662299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.981277411663536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2251866318861377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0892449272543181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3708844018469777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7906916170199211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05118544887740086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1739394469708622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2607862448758445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7063511266426494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.981277411663536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9995010448687532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6012825617881021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42225222471377877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4616004162702592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0123939063484717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8792466791301324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1459308003274553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6044371794869936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.09605238987222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5854557131693494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02077637121722886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5814880438340484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9731041920938686, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4241213717231447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6520156228737541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4604575970509557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.229553203913292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0100637882396173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8643126580098048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.697037236136935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41848464604264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.48597804508025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9222847968753873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9454323978983674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25960627831316985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.977558353176302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8873110812117494, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8970445307336647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5040637217143753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932844906993192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04007531592319005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5735157742897925, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8902972664909701, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05671244507174816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5086081773262414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41848464604264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.62711455434556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6722086498943545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9683356324011136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1152518389521533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5946810397865867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4412978208096665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25960627831316985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.977558353176302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8707610119493991, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0100637882396173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05671244507174816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42065865096008503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41848464604264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.48597804508025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.546358072188909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2524383125182466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0491056337358318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25256737326459694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.977558353176302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7036512583071626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.071338145783073, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1159530935034902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6118204800050546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7364587959514739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18075831638822026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3017261327829543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0733210783484302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650176770795809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2429303251773334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8386798336188135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9281263045441754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.728666198408766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5710182792678258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2166077391610153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0995159616755705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21023605913397203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
species:
  - id: 1
    best_fitness: 2.127491702562216
    last_improved: 85
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9831
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.265285970894093, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.233633261785255, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8748668610857859, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3432763133923116, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2690178103978647, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.5507185670496604, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.41916690013316227, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 196
    best_fitness: 4.918118289159479e-13
    last_improved: 97
    created: 94
    members: [9919]
    representative:
      id: 9884
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7300812768939398, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0766868635725342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.1546806021888836, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7558693798540228, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2580760889548548, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5912646941323925, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2700901862914039, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.117449587445462, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9181546130363221, enabled: true}
  - id: 207
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9931, 9990]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4742508417251632, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.18856013399318428, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2734965750453757, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9192428138707918, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.11182839420821222, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.18673445939734667, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5565047423595305, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.40771327512684696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
champion:
  fitness: 2.127491702562216
  generation: 85
  genome:
    id: 8516
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
history:
  - [0, 0, 0, 0, 0, 0, 3, 6, 20, 0]
  - [1, 0, 0, 0, 0, 100, 6, 6, 20, 0]
  - [2, 0, 0, 0, 0, 200, 7, 6, 20, 0]
  - [3, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795518e-44, 0, 333, 7, 6, 20, 0]
  - [4, 1.4457301018579312e-43, 1.445730101857931e-45, 1.4384832887955185e-44, 0, 415, 8, 6, 20, 0]
  - [5, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795519e-44, 0, 500, 9, 6, 20, 0]
  - [6, 0.4653638036933314, 0.004653638036933314, 0.0463031138359016, 0, 696, 10, 6, 20, 0]
  - [7, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 700, 2, 6, 20, 0]
  - [8, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 800, 4, 6, 20.01, 0.01]
  - [9, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 900, 4, 6, 20, 0.07]
  - [10, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1000, 2, 6, 19.91, 0.02]
  - [11, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1100, 3, 6, 19.67, 0]
  - [12, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1200, 5, 6, 19.71, 0]
  - [13, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1300, 12, 6, 19.64, 0]
  - [14, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1400, 7, 6, 19.53, 0]
  - [15, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1500, 1, 6, 19.46, 0]
  - [16, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1600, 4, 6, 19.49, 0]
  - [17, 0.4653638036933314, 0.009307276073866628, 0.06515093251706632, 0, 1700, 4, 6, 19.52, 0]
  - [18, 0.4653638036933314, 0.009307276073866628, 0.06515093251706638, 0, 1800, 4, 6, 19.59, 0]
  - [19, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1900, 7, 6, 19.62, 0]
  - [20, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2000, 5, 6, 19.45, 0]
  - [21, 0.4653638036933314, 0.004653638036944218, 0.04630311383590056, 0, 2100, 8, 6, 19.38, 0]
  - [22, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2200, 8, 6, 19.45, 0]
  - [23, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2300, 5, 6, 19.43, 0]
  - [24, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2400, 5, 6, 19.47, 0]
  - [25, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2500, 4, 6, 19.53, 0]
  - [26, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2600, 6, 6, 19.57, 0]
  - [27, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2700, 7, 6, 19.42, 0]
  - [28, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2800, 7, 6, 19.36, 0]
  - [29, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2900, 6, 6, 19.34, 0]
  - [30, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3000, 8, 6, 19.33, 0]
  - [31, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3100, 8, 6, 19.29, 0]
  - [32, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3200, 5, 6, 19.25, 0.01]
  - [33, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3300, 4, 6, 19.3, 0]
  - [34, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3400, 1, 6, 19.37, 0.01]
  - [35, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3500, 3, 6, 19.36, 0]
  - [36, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3600, 8, 6, 19.24, 0]
  - [37, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3700, 6, 6, 19.39, 0]
  - [38, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3800, 7, 6, 19.35, 0]
  - [39, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3900, 7, 6, 19.29, 0]
  - [40, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4000, 6, 6, 19.3, 0]
  - [41, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4100, 9, 6, 19.35, 0]
  - [42, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4200, 5, 6, 19.4, 0]
  - [43, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4300, 6, 6, 19.48, 0]
  - [44, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4400, 8, 6, 19.37, 0]
  - [45, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4500, 4, 6, 19.57, 0]
  - [46, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4600, 4, 6, 19.56, 0]
  - [47, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4700, 9, 6, 19.76, 0.01]
  - [48, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4800, 4, 6, 19.63, 0]
  - [49, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4900, 3, 6, 19.69, 0]
  - [50, 0.4653638036933314, 0.0046536380369340356, 0.04630311383590141, 0, 5000, 2, 6, 19.61, 0.01]
  - [51, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5100, 7, 6, 19.61, 0]
  - [52, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5200, 5, 6, 19.99, 0]
  - [53, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5300, 6, 6, 20, 0]
  - [54, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5400, 7, 6, 20, 0]
  - [55, 0.4653638036933314, 0.004653639843993199, 0.04630311365428886, 0, 5500, 11, 6, 20, 0]
  - [56, 0.8976594302798769, 0.013630232339732085, 0.1001887019176719, 0, 5626, 6, 6, 20, 0]
  - [57, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5700, 12, 6, 20, 0]
  - [58, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5800, 3, 6, 20, 0]
  - [59, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5900, 4, 6, 20, 0]
  - [60, 0.8976594302798769, 0.008976600488045768, 0.0893159849712569, 0, 6000, 5, 6, 20, 0]
  - [61, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6100, 1, 6, 20, 0]
  - [62, 0.8976594302798769, 0.008976594319992572, 0.0893159855911481, 0, 6200, 7, 6, 20, 0]
  - [63, 0.8976594302798769, 0.008977045328599227, 0.08931594036555476, 0, 6300, 7, 6, 20, 0]
  - [64, 0.8976594302798769, 0.01169118062358718, 0.0930491198917632, 0, 6400, 5, 6, 20, 0]
  - [65, 0.8976594302798769, 0.008977061110931477, 0.08931593879725175, 0, 6500, 5, 6, 20, 0]
  - [66, 0.8976594302798769, 0.008976594311269947, 0.08931598559202507, 0, 6600, 6, 6, 20, 0]
  - [67, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6700, 10, 6, 20, 0]
  - [68, 0.8976594302798769, 0.008976594302798777, 0.08931598559287637, 0, 6800, 10, 6, 20, 0]
  - [69, 0.8976594302798769, 0.011337672681000738, 0.09212410551361519, 0, 6900, 10, 6, 20, 0]
  - [70, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7000, 10, 6, 20, 0]
  - [71, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7100, 7, 6, 20, 0]
  - [72, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7200, 5, 6, 20, 0]
  - [73, 1.0124278957322732, 0.0191008732601215, 0.13395216910887822, 0, 7366, 4, 6, 20, 0]
  - [74, 1.0124278957322732, 0.010124278957322732, 0.10073530372299076, 0, 7400, 6, 6, 20, 0]
  - [75, 1.0124278957322732, 0.016938280850230823, 0.12085635797115057, 0, 7500, 7, 6, 20, 0]
  - [76, 1.0124278957322732, 0.010124509667446017, 0.10073528056169138, 0, 7600, 1, 6, 20.01, 0.01]
  - [77, 1.0124278957322732, 0.010124340485531166, 0.1007352975410328, 0, 7700, 2, 6, 20, 0]
  - [78, 1.0124278957322732, 0.020308575833518326, 0.14173258920872914, 0, 7800, 2, 6, 20, 0]
  - [79, 1.2431400265985688, 0.03267995818063115, 0.18677846897264314, 0, 7962, 3, 6, 20, 0]
  - [80, 1.2431400265985688, 0.020959342574009887, 0.14928917313939877, 0, 8000, 3, 6, 20, 0]
  - [81, 1.2431400265985688, 0.015145986586774686, 0.12633870442952025, 0, 8100, 5, 6, 20, 0]
  - [82, 1.2431400265985688, 0.01243142157325112, 0.12369086876171775, 0, 8200, 9, 6, 20, 0]
  - [83, 1.2431400265985688, 0.012497024554104098, 0.12368599876028095, 0, 8300, 2, 6, 20, 0]
  - [84, 1.2431400265985688, 0.012431400265985847, 0.12369087090299619, 0, 8400, 8, 6, 20, 0]
  - [85, 2.127491702562216, 0.03370631729160792, 0.2440902801765425, 0, 8516, 5, 6, 20, 0]
  - [86, 2.127491702562216, 0.027960961107245486, 0.22122782280172285, 0, 8600, 9, 6, 20, 0]
  - [87, 2.127491702562216, 0.02795425155917955, 0.2212286605428719, 0, 8700, 7, 6, 20, 0]
  - [88, 2.127491702562216, 0.022733226160538675, 0.2120331366024272, 0, 8800, 6, 6, 20, 0]
  - [89, 2.127491702562216, 0.021274920860482736, 0.21168275127438327, 0, 8900, 9, 6, 20, 0]
  - [90, 2.127491702562216, 0.04037442075260809, 0.2830392549715284, 0, 9000, 4, 6, 20, 0]
  - [91, 2.127491702562216, 0.034677354949512684, 0.24904261628679586, 0, 9100, 7, 6, 20, 0]
  - [92, 2.127491702562216, 0.04199517296427677, 0.2584776735702169, 0, 9200, 5, 6, 20, 0]
  - [93, 2.127491702562216, 0.03467735494883462, 0.24904261628689192, 0, 9300, 4, 6, 20, 0]
  - [94, 2.127491702562216, 0.03473771433102804, 0.24903492747613065, 0, 9400, 6, 6, 20, 0]
  - [95, 2.127491702562216, 0.021274917076223202, 0.21168275165471218, 0, 9500, 8, 6, 20, 0]
  - [96, 2.127491702562216, 0.0212802602240582, 0.2116822213235786, 0, 9600, 8, 6, 20, 0]
  - [97, 2.127491702562216, 0.040965302444567156, 0.28697592448663317, 0, 9700, 8, 6, 20, 0]
  - [98, 2.127491702562216, 0.044181814363974024, 0.2878244224966428, 0, 9800, 4, 6, 20, 0]
# checksum fnv1a64 778e4d6e5ba036ba
