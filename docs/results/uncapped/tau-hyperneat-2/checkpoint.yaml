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

rng: 5043160618217864009 17747380114879641006 4907753892011319717 10623664395176223105 12206886780049127441 17832680038574078647 6541774261729956009 2338188179388305118 4813290862224948800 4631179125366055720 3650765105395911285 8315968790940214525 14773867665305909093 240668166954968998 3746035080541967553 14641994731492723735 16755350583480506621 16620994670223325708 139508614836689353 313859175909527038 15724070538507110773 12706623502816977610 916692179171045693 340619439939248131 13026638558907203450 7925871078337439622 17954295902513027381 12889772801461957070 16612430253614069526 5322926249384140852 16662483269007934146 2527508061474479256 17131093134946741668 3503505728386387346 5263688161468143455 9348226539930412463 11637833608816196679 10391714513560998382 12534175563648470807 14653666989472763022 17425716484645612954 16896547733387583236 668227348703455627 4645828100064848241 3386713936859809451 14886270582011562351 8763086001135269695 10762531292528885945 9267304518261610083 18413002835680170247 17513313578328642406 17917984834030998615 8576298335639191451 13351374991018759630 6762422497361358431 16704393725501159592 4487391317600388604 7634676688800054226 13980187568666790894 8797820781704683757 2891929278955018058 12982675728814499400 9863694616834552131 10660022869913010022 17626134706250404641 5121204095987509343 17694247985630064805 1615412287459786170 4185409978127536449 1523677679516130139 13829971665409408070 1743123239018771667 3638009559599626806 13601680416084030686 8157879043376774218 1844175182917761304 7363751757107516213 11066667762395924179 1505855288205869190 10819021491805745900 2679876470684311154 12722173233361207008 9900480148307759228 5997360720741808962 385503500240922362 2688820666824083568 1510130296820686111 14978760090566728523 14520809485465065151 3564919950743213424 15585472843255173607 509274286018080358 1535907781129310067 1261093820786897349 10821912155715861760 16886986968315935941 15899274496372368118 11360104728473292718 12405824850138332777 6449161982703927817 14988450773722478965 12932862691650365704 5418484640933307339 14710557897452251679 13561380101496555537 14805607121914060994 827383112036852121 14831440131469586099 4138473294639581105 12984280089243741406 12539752358220464313 15172113519755225830 8981900263465279423 3255153929560802339 1772397651156286982 3080074001287226548 7976648738904212795 4711894273957713699 16914403303499843804 10322043672218916791 13149652630099420103 4546075730180156112 9553159172895643929 7660318896498163545 17187280772347701334 5279917183356416109 12157677859010455615 15951288035938701289 14870054941641723561 4181625001205897252 12289261244273944280 15900501070696649904 7283059933324777538 1288541115688725338 13268050291089636246 2779138040246721089 2722133810916795829 1920225134316504359 8885748760823392154 13785349232996300526 11134742796924659546 10686022018166784761 9347120738669794404 7926470835053322255 13747701758546413871 13935416307200709909 85020193338844341 10562078689554933230 17930676149614208660 11355442771723559606 5256576096425337918 10064866126537047014 15347668114913564647 7123219202940022644 3227787999406392667 7753997876612630263 2791598132125652559 14259196705517826716 2381957037145138644 7477626300536968843 4898584151722455836 2307879781238920767 12186016725822918651 17209868267913875307 17396182036409462824 15326890090493550423 5350860526900311927 619874766693670031 246669491794486285 14875963648052370185 18351972742292366548 8272087492035572693 7107783977272634118 16045811493978984429 17552512963864014412 12916484843567352880 3456722960612463878 18327941824325777236 15562738931424170064 963380815921734844 12280698511867411404 10793792019782906032 13652279083166869072 2028862510894066403 8110747219602038833 7035438341831938289 17612375645404528394 1756592682602955127 11827877461520912760 15884567871568393957 2114800091350032829 4941327740370674787 17848293472632295719 10848359212529592560 8034644902135592940 8961558717326116557 14670192052658109802 13105080205438654102 5886770081637782011 9943957717635774425 13519596569764111221 2953622041308816275 12245723631785356036 6687389762413729786 3526408709340454054 10951761435072181879 10161365330359803809 89332736726875057 15714869787979963408 15540019839668110996 1644212617993834643 14205206051410010259 10074027179618897999 7457267433397256006 8253965929570965126 1831678414517192524 12750153198468321258 15320098290307830290 12890484076625995903 17282175382401149205 7274368680909450973 14496514401438488766 1095971206762934936 17694410934857652135 1116784623446720129 17203011818630274826 18311583732653159844 7233310893286166600 9597076404129506423 15813373224353966256 8091101680095801216 1198660449003395780 14759644281896467662 3294835438837085579 1305317044350450916 17408337104968996350 1174312982422339213 8634691900012026247 7112882017749117589 6388968348411003341 8664074699234982267 14487833732652446853 7849368809571410155 17905096901575417405 8053920025945858204 8302776568141966310 9564958994520623598 10330866837368287485 9825298268447257445 12701123467809869004 8979515153199618796 4326726455884064092 1702312145224394873 1805238180792771978 18168379418544483613 11275114086378721705 10861778812836349902 18212630905332244745 2440385798958367000 13495539545383711643 1221440050297131181 10033453116831031405 9408478968942806374 1877727058954607560 8368487115582690374 8205076372994341047 14678128274411907246 9372232907612562852 4035479551782580789 15763218898774324613 14102661913323705491 10322377665354774886 4078422643100228056 13788469330031086850 12564398756321662882 12396570617434936091 11394319238335375297 11880433014754288259 4598550593668688038 17494215138584883882 13217042964894066287 16964456236600963393 6854822289727800010 5215444802567575618 3059363599398533419 12189889633704963453 1522777766448554369 280532857006385899 1218577182705756828 9374397565064604550 7046231083924189167 11158576591246998698 8831292490332048516 11447215745620232874 14501345476223011150 13822279510909852262 3175406632242120409 15331914171054582860 647816356617330469 790392617800245650 12741005714172842699 1680845740620073213 1803507213372537861 17223975930254159414 3887644187127913609 4788500091986901914 6493498101095451472 12698050196279098 723564304217821476 14177953620105133179 6703772058474019038 10268044219961156282 80
next_genome_id: 10100
next_species_id: 122
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 12, 26], [9, 7, 21], [10, 7, 23], [11, 6, 25], [12, 5, 27]]
  splits: [[2, 7, 10], [3, 6, 11], [4, 5, 12], [4, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9316859474875954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2077037931847423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5192511911790954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1920135281797426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3852525543766219, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46334119760167214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079673771645938, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6818448422875458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8529245215494492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.109925177749872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3227266744963585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27738742568962943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11200130820823961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06960476899083023, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05883086471993007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0621291093970332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3742409688962066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26061752483505884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4411474394611075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3196547548680982, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16208499256613612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.42836573960466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6162992313292277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.486579056078929, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13399514111328925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45662474508039663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8898497564897763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3503681603350737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4602640263352178, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8304744291312993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.416616335682095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.081187741990603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1708861485373303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22538733792272048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3183462575169531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9479038792846479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8672501212629782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2433792710599998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.771191201155287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4692008954383804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6200951885470273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1454778133925478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0456616064084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9911003009614101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02139882428364126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0502457224348087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08422985334597043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3282621306215162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08171895445354456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012155016151759734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7646794577885434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31478205609787346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3969781459389584, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3854563411149072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18232509916947048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12326067451648243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7413579514990645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4888532161469134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12164984352618446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5251300740268168, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01944339172467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9553029451586259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7982941996642758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26879133591322274, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3714502827066442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6239361971232613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5640986943047779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10120640788885193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1881923307207358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0672560043857198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.339242173536103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.986850369912605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21015809457138934, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7262020363164239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4456318951512546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5197442098657753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0534115476083149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.689307738961491, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0944224888541989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41539486272360837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7599131322019512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6900303932316914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.807427735376632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6887310533756488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29944691304040477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12156696656535321, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8596939014381976, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5260400082350163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2123732621724415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5964859275565613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49023976110461986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4408969520936693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38783495634782206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18967186281957274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8179900149272755, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5751958040237128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09603463056410874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9162531211190112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7128140360140297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3232328730414624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.968019057713386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6456367914564816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14622865370022248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4550223579294415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1237865259020043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011061096978026375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15199788759308364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3561108438844913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7391429680983872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5238008462960622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4380044179383806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.563142566748836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0069429033103495415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1323207988133825, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6246046679088837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9683382228122857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018219529469832046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2588649541065877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624762371798763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8224469834887513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35305235884563724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27076230651789646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3593127159821814, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3794023138519682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2793820519679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2469217308257443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7581325902122764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0784114331268555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9845332538597553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3631280294744215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29252135889850134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9509529122149213, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1440839077287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2672102162425839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3955581182942812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16614917660661627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.403523123424254, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8782988393998068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7092990399054102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7440370028131117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2815561650100427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6797148494320535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47590092914529575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7871555486500136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0507786348448884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6460432844181547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5836837718660102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004930590084910036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8639108129387328, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7672694502575523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9835194273050604, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.698735158949446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5703324344004113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7440370028131117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.103676925778871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2178147391021588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47590092914529575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2534799163006987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3998981073115129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1000831790812324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14132588357552867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36831549221393867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004930590084910036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33147969850851916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5571746696644533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4242131637008524, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6689896647581868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.018811114668149997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3302312786906283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.616844438345461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8097453047174071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47590092914529575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2141165390169132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5548390077420922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0449053909544115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6109741524744193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29612849214849035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03391028050579775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2847443870977321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1114587867112444, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.535552265564169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6689896647581868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5756575447681014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7092990399054102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2132702111981533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2657634047787383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07192075544146936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7590918060581302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4959470313502451, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6288677455915491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0449053909544115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2569589676333561, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0575852314992103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36831549221393867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03391028050579775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06944856621840834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2604337695852252, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1112256450698172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7902121985852767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6824366006267422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46670583935070026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2815561650100427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4622773485336098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.053056524494990265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.021325213733707882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32114051992720705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0507786348448884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7355538408173687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08347397596879169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10781120363143071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2860121475213744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7672694502575523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.033844969722605, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9930480999749132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.927789761904278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7092990399054102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7440370028131117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8477164920606297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6797148494320535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47590092914529575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3870371468759182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0507786348448884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6460432844181547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29612849214849035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004930590084910036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45306604904401915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7672694502575523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8716234664987796, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.379055913364497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6689896647581868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7147232386362425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8710889541521148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7092990399054102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.616844438345461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6797148494320535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5230921580117277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1353856760686769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3998981073115129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9083953202989907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16167218725286087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1117272012521307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35990260638950955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38505037597626574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5571746696644533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03269741521422753, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.272129094663515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9086161940706199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46106410609037196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.616844438345461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.034480050988305866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1492921216682945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020546214604239, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6288677455915491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0449053909544115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6109741524744193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3768400499713659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2118234844831908, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06944856621840834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9260523721350984, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.272129094663515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9086161940706199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7092990399054102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.616844438345461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6797148494320535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2855421178147134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4696910524957642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6288677455915491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.558807782154143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.051504049593065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9255654089116991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29612849214849035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03391028050579775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0957008597836577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8716234664987796, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6689896647581868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3453010799778915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.044490154221993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.616844438345461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6797148494320535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7452918062126013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2141165390169132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6288677455915491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0449053909544115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6109741524744193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4334063070122969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29612849214849035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01257668865781221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06944856621840834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28859271708091594, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2472090598926493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43895110292184114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20779808480158657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.13656037089649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7440370028131117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2815561650100427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6797148494320535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39178633491662834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43032104913820207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37928835652904147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0507786348448884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27059164126687163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08347397596879169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10781120363143071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2860121475213744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7672694502575523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1926445022994694, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.698735158949446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49516882666022916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5703324344004113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7878752494398211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.103676925778871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9513697755022255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5230921580117277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.308805242184713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3998981073115129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6460432844181547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6147225731763253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35990260638950955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38505037597626574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5571746696644533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03269741521422753, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6857245347439744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.272129094663515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9086161940706199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46106410609037196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7440370028131117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.616844438345461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.034480050988305866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46660256668583927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4722789486403803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5287722482207364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7844335733877905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6109741524744193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1467873299433169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9181952276360443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07016359979765169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9708539592647676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4794808073685792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9260523721350984, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8782988393998068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5526542362011573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5878059383601414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7034674722675197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.824485395864786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4195120216027788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47590092914529575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6558058602977616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564057855883191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0507786348448884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7355538408173687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5836837718660102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1009097228851638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4406651193299078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4017381628700094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7672694502575523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5618515698834956, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.60236314076373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6689896647581868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5505026240807543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8710889541521148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9555089298378228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2657634047787383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07192075544146936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5230921580117277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3618495045796952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6288677455915491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.705685624397656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7163407261485928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36831549221393867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1998152226466781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38505037597626574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06944856621840834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.417480364663794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7589100426988866, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.874382208799407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.698735158949446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5505026240807543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8710889541521148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5703324344004113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6552299443814715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07192075544146936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5230921580117277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1353856760686769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3998981073115129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9658919852063954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3455399825778127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36831549221393867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4616143648291279, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.54132754608208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5571746696644533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7589100426988866, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2472090598926493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5526542362011573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2235293085198244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5177995421583235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8745777558871037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30896929811663354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38754742768711903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6558058602977616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9879216452064216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0507786348448884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7355538408173687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41966564031053943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5836837718660102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.967134019624565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9979149584021081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.00395602167261444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1916994961648273, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5468967375143206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2472090598926493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3533477713992525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9485569857171017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2235293085198244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7440370028131117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0445652908346963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4135283962904207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38754742768711903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6558058602977616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9856599307604703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.603812830071913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6460432844181547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41966564031053943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5836837718660102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.967134019624565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34121869577548775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5571746696644533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7971198049642885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03269741521422753, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29438438444771575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07932489719662689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2624085642663436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.595472890458406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0024700523766503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.125846996125624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8881172250697642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5651475683555762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.567059687604653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.952288812556206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4103965079961909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8755048570459356, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8693925632671633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07932489719662689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6991419630194515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.595472890458406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0024700523766503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.804801336065658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6459370426943187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5315878036524087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.13655235160898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.567059687604653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.952288812556206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1947758421185197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25969144412957595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8755048570459356, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2052360461118866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8693925632671633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33500715479772225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8538709225826892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5465764681624217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.00027897600943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.936582733880626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.125846996125624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8881172250697642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4383501553692977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060945398653699745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.182668978235081, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.65338438835462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19995316031643912, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8693925632671633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.004803485738580887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1285767624800498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2624085642663436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47008290263683733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0024700523766503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5835170640930536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8881172250697642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5489691774371066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8642591252625794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.567059687604653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.952288812556206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4103965079961909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10633847640991903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47309689710574737, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23051656004197763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18059843714158208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4104723130937753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5258070254350409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.992395457682717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.936582733880626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.125846996125624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.363302000435999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6818675438915924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3595311896883486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.328681921813589, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2608977117172796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4003539316381457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4873499053401549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06477271264883, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23051656004197763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29438438444771575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33500715479772225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4717912708358871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.258237974249377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18400165543188884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.588509491561329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0180455670928708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.255254054310409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19704409139550494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24421675057343648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02119767537401518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4003539316381457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4277110137206729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06477271264883, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29438438444771575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07932489719662689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05177975691775938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2624085642663436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.595472890458406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0024700523766503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0180455670928708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7173402436512816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16169580485615376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0457191852584375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32544031130336304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8673799519911536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6896704683911672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8755048570459356, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29438438444771575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07932489719662689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2300474826269943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2070281807818364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3320446253949956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1999355531389342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.273649982435513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8945460320008487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5732631419127148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8881172250697642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41371989783527, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06426996106734517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.182668978235081, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4103965079961909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8755048570459356, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29438438444771575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07932489719662689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2624085642663436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.595472890458406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4044648599357583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.125846996125624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8881172250697642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5489691774371066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.567059687604653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.952288812556206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.65338438835462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30506286146361394, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9550488741805812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48333952070728015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33500715479772225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.258237974249377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0095150438898983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2117074167673865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4541510747245252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.738336763341235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5489691774371066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2792793336823881, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.029792189338532893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4003539316381457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4873499053401549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06477271264883, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.143039135743566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4436759774689605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6426060227609858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.473599245468569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9476680156421333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44680045810156555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0588995075769745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9047552781395998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.030595647892975197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4975361478969524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20126746608291737, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7809599026922148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.246565291763143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.737631901733337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8091117839086418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8888055709819638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9369846951555498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.47176438963131995, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.213092657457635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.154513873650851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6540204288976965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4327312892085875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18850693499714863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5587292005941722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4443759250810384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.960731275013442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0904306448638057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600993791908802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1541081807466267, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.106495051023834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3660324148300096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.747742475848074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0916339387981655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9707095316929277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.510300475287513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36149857597535173, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1911528282110293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.19715415877067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7977900994222492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.737631901733337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1200447493360346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19727592658098936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3459422882241279, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.602057769855984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.797644202318575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6173955311408789, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.889716328011046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6359056824985369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.937217375201853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8981421717300921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061232061472562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5540888219159738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1343639247811756, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8568166446852645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.737631901733337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5161414341018298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4528136701789216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0412875805936994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.175462114190771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6240497197168615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23213027644731593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25630477750857167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.737631901733337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3375101205684259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5103761423166944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3459422882241279, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.280252693152775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6070795930406718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34165418633547173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.665048785983842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9369856787758551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6682820798212417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5922002604418255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5929793053782375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0028089245717515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49293087108375744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0991440016965015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10935727369420781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.737631901733337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6360443426586166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8776597996124078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.98980225806454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24538782351044125, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.44332093191874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2862634297218443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4619998437439086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09092725424856662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3222478915623066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19653582899137795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7887345733893971, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3542298598187119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8525956850124721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6497265193770199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7750557845569437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.018765619518356202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7739056889513586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9990540046107289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.007201000646784417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27738091235045687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.950848513499994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25545672426708266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7321112259389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4898885262499264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6213687350378394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.164252580873869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6357578705954425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41776995887503654, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4355688953499144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08375536710310938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4279568885753358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9791461304984144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3296727765058359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2983207284984133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3459422882241279, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8216582069944183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.72419730807137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5537396203446647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7731215996906124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.883986164353309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3459422882241279, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3659727435510183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2954336657320284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2493005431856271, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.780635696051168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.00021493568772879001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1504771880962494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2483196550029287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7245270013079166, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31421897697174717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.205009513733284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3850230838281448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03986770754911667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5774652277407935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0442650878515334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5752253807095281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39036883428900393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9112344136184778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522147086777165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09267546339366367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647279359979411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6223933168382865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6324128909386817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5681107094961432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22405206705939906, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8807263379906503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.375845044839853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4505630573934951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.737631901733337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3136234949943413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3459422882241279, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0936604239713112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3644458637479251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.721725994023676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.360715404305059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.396655615223815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0633013476855595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22923781320035258, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4148286513069035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17581165345107397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7919069292075153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2359651227859585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.812365292640894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484084985768279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29766146865747695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7129624687990197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0233554784124543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3459422882241279, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5359239068626884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1985633040008212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1075514952886945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4825365170806986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5012426184791866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39413322304932674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1695235990329413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9846436790309233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23034724292064962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09675894815458586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.28186996284327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4811085865810094, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4058795590856974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4586736259533921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2287385843823553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2096747453028462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.759499442429318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.218049256645645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4087833296789535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47349773600655093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7432697598215798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9277218023652728, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.759499442429318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6922339890817684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.343411587490196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9943416959485412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9340403582973074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.876100274885542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7598774235368653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7185030788634293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.233719604498009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4854817489725827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.209653504494522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7598774235368653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.233719604498009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.343411587490196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1400919587969307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0065837347042446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.678761774275404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.579367845960008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1792666468654183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9224200796059668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2024292456721062, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6721121545617015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7167737867444193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9649955534424133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7470177623240515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7855464006225585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.116380773385371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0059825256349417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9634336532669707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.785773038689031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17252482896356947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8183134673948151, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42614494573323647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2185975765067587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7695013816802734, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1090297123888858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0791435805243319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.605603397120333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.471582752995554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327758535810806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4261621554617094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4762576856203604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.250941759580236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1780106240638804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.366752455572382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27191672264595534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3228217801876785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4471318277163787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7130365564802265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4948821227633968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3428760011991798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7128559102293206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6364047374356983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5586753541636864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1726112619239268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2880106645921683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7598774235368653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18828178458062422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.527708076526674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3417090272018608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.994572929394082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9694034495010044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6655374530571151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6310611469248928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7818300120485151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7494763676675238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3827461852839775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.098215895048561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.343411587490196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6226919999277928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.028268275760671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5121247385840518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4053640906853673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.050523737810473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.876100274885542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45737583407772847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5012282173630496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9699994169872227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.233719604498009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8921348948497092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.876100274885542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7598774235368653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1958566104572075, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3111433487312842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7679878479783573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.759499442429318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.233719604498009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.343411587490196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8860162959259675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3678550923018533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6650261661825003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4796322771671062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7023592017373669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9340403582973074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.876100274885542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7598774235368653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8097288600556616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7671931188024289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2032594669629866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13523175691071043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1619332349259262, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7693576076428146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9202474445250866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06257695218490655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3354054960788708, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1046301664490046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09048726891365716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4307753851812981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.390398426725157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0857217263990937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4904972436560597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4090284468522547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7880328763398836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07129075366233592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2212572715816734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6237689651001415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18190890209249108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.213136536317529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0239443389904386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8769072879574874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17727690301093774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2295249492692142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.947816615552437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6528882992383305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0134170046993227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8513247398404085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.512401265534157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7698752107672401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7558398528203775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2332034139864239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634623164191321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31871343623860504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3255285015314997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4300977086745175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15606070625163215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3164700064798439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.097183481453074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33850302076156247, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8769072879574874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47963395436080924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2295249492692142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4603285959493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6528882992383305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0134170046993227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8513247398404085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.512401265534157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.392124641311847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7256170560474027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9637835814418695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634623164191321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31871343623860504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3255285015314997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4300977086745175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005779503997839774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3164700064798439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.097183481453074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.304465127558935, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8769072879574874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2875312071898479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2295249492692142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.215077848858139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6528882992383305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0134170046993227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8513247398404085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9479717796531797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.392124641311847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7256170560474027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5276552037578024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634623164191321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31871343623860504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3255285015314997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4300977086745175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5019556344277559, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3164700064798439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.097183481453074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0610290774814466, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8206463735459978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47963395436080924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.850759372286143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4603285959493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1641221996738411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.952617909798595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5380020587773378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.471767106670854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.647370106430639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7689294426914033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7256170560474027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9637835814418695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634623164191321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31871343623860504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3149220608886312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4300977086745175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8158285059524315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3164700064798439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.097183481453074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7936949399520454, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8655787030296074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47963395436080924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2295249492692142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4603285959493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6528882992383305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.721306235455959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8513247398404085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.512401265534157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5217659847379719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7256170560474027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16911319942846326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.507878348603669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31871343623860504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8005241260553995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4300977086745175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5019556344277559, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3164700064798439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.097183481453074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9570082381743816, enabled: true}
species:
  - id: 88
    best_fitness: 13.442987695868018
    last_improved: 93
    created: 70
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.404087913897115, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.277361454435462, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3116632062891798, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0678900550345447, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2781279340839564, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9654204358152052, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1304798962597777, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.42834350918890374, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6048742603597246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1756837146097956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.8754668755717325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4852749279427451, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.30041028757246135, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.09757562175597183, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.073160130037997, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3715742032975793, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.43572165294278653, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.47779827138577957, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.022603620586341605, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.39614608408568974, enabled: true}
  - id: 97
    best_fitness: 14.658962764503588
    last_improved: 82
    created: 80
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9988
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.941552156422296, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.698735158949446, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.582085911582815, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8710889541521148, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5703324344004113, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6823504931534896, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.103676925778871, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9513697755022255, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5230921580117277, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3717202784085858, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1353856760686769, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3998981073115129, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6460432844181547, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2107575078396663, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.36831549221393867, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.35990260638950955, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.38505037597626574, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5571746696644533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.376184948825011, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.03269741521422753, enabled: true}
  - id: 102
    best_fitness: 13.473913532410913
    last_improved: 96
    created: 85
    members: [10042, 10047, 10048, 10049]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6174560760001035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3077853833312948, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2624085642663436, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8280573528030017, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0095150438898983, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3615884562982725, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41793668538424306, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3348179455906206, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4847701614155865, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8364938448164566, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9279345952662373, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.182668978235081, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.38289372535448296, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.06477271264883, enabled: true}
  - id: 104
    best_fitness: 7.58740650130098
    last_improved: 92
    created: 88
    members: [10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.5433071540056282, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.9934916031867447, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.557259688965112, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.758137458926616, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1770600603325495, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1962026838620488, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6962345219969863, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6919927768480612, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6640754220937046, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2691463599796753, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.644335692823039, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9189519454687576, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.48041689334387183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6558096165113203, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.17813965767519147, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.2470711886604686, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.05691476745588808, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5932687864789676, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.613077220322792, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.03961294498053325, enabled: true}
  - id: 110
    best_fitness: 13.52805052379576
    last_improved: 99
    created: 93
    members: [10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0114426761613036, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.148061905562433, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.32201442450558954, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.25428548703524856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2144434187525979, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.1888059351647096, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.459344647213407, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5014057243169643, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.944801955549022, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.953739869490722, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.16527071328956155, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5121870744774061, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.526981244926571, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4142258758715584, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.897113122177547, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.726233240583456, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.2193014702811857, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5130423839201645, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0419905402935605, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.18173141403649, enabled: true}
  - id: 114
    best_fitness: 4.863667216738186
    last_improved: 97
    created: 96
    members: [10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8769072879574874, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.47963395436080924, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2295249492692142, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4603285959493, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6528882992383305, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0134170046993227, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8513247398404085, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.512401265534157, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.392124641311847, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7256170560474027, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9637835814418695, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5634623164191321, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.31871343623860504, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3255285015314997, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4300977086745175, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5019556344277559, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3164700064798439, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.097183481453074, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.304465127558935, enabled: true}
  - id: 121
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10040, 10041, 10043, 10044, 10045, 10046]
    representative:
      id: 10040
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5219515048175117, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.29438438444771575, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.07932489719662689, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2693464807049715, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2624085642663436, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.0756886687626888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.595472890458406, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.0024700523766503, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.125846996125624, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.2372156444912257, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.365791264788383, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8881172250697642, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5651475683555762, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9126852515959278, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.1984839679989198, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.567059687604653, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.952288812556206, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4103965079961909, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05708971619629266, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8755048570459356, enabled: true}
champion:
  fitness: 16.633846069322246
  generation: 35
  genome:
    id: 3535
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8583745901256417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6670104485712587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.306684380007316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24702679625016455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3008660827305012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.010971366762867307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6987207487226641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8611402932992691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5728014081203912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27462852292546025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8962607140070435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02565349967366079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15585624776618412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25951246017732665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5336347916076021, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.222536446643742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09443672781944837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0640851970924061, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1732383590466644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04869932231299012, enabled: true}
history:
  - [0, 4.4830486281508755, 0.056645492424299525, 0.4600383125386511, 0, 67, 5, 6, 20, 0]
  - [1, 10.27598260078557, 0.18689745860392903, 1.1305197264940425, 0, 181, 7, 6, 20, 0]
  - [2, 10.27598260078557, 0.16352575419800744, 1.1156015940376995, 0, 200, 5, 6, 20, 0]
  - [3, 10.27598260078557, 0.18659378432998877, 1.1254173247386936, 0, 300, 5, 6, 20, 0]
  - [4, 10.27598260078557, 0.18252287464771025, 1.0413761315373016, 0, 400, 5, 6, 20, 0]
  - [5, 14.268699113926385, 1.8888844464636632, 3.5709832347331223, 0, 549, 1, 6, 20, 0]
  - [6, 14.268699113926385, 2.088646478241223, 3.705275880537729, 0, 600, 1, 6, 20, 0]
  - [7, 14.268699113926385, 1.8591345217344741, 3.2738343450497345, 0, 700, 1, 6, 20, 0]
  - [8, 14.268699113926385, 0.8740697776076655, 2.0419451854686796, 0, 800, 1, 6, 20, 0]
  - [9, 14.268699113926385, 0.8266375158365821, 1.96340999559221, 0, 900, 3, 6, 20, 0]
  - [10, 14.268699113926385, 1.40049690413988, 2.48186891332109, 0, 1000, 6, 6, 20, 0]
  - [11, 14.268699113926385, 1.3443308375562177, 2.3993773768819286, 0, 1100, 4, 6, 20, 0]
  - [12, 14.268699113926385, 1.2604599176881104, 2.364082303486271, 0, 1200, 4, 6, 20, 0]
  - [13, 14.268699113926385, 1.268923475195121, 2.2202074425606964, 0, 1300, 5, 6, 20, 0]
  - [14, 14.268699113926385, 1.3761501580805509, 2.5269130873589134, 0, 1400, 7, 6, 20, 0]
  - [15, 14.268699113926385, 0.939080703867573, 2.123378883826532, 0, 1500, 7, 6, 20, 0]
  - [16, 14.268699113926385, 1.2283548388636822, 2.508309661030692, 0, 1600, 6, 6, 20, 0]
  - [17, 14.268699113926385, 1.1924492467232526, 2.5998571352110833, 0, 1700, 6, 6, 20.01, 0.01]
  - [18, 14.268699113926385, 1.3013353558075407, 2.4042335622781743, 0, 1800, 5, 6, 20.01, 0.01]
  - [19, 14.268699113926385, 1.333189420378919, 2.430122205926469, 0, 1900, 8, 6, 20, 0]
  - [20, 14.268699113926385, 1.2188608194608586, 2.4933552683088522, 0, 2000, 7, 6, 20, 0]
  - [21, 14.268699113926385, 1.7792516081032814, 2.896760527005071, 0, 2100, 7, 6, 20, 0]
  - [22, 15.710172980681765, 1.9505071096774427, 3.3148159943053694, 0, 2297, 5, 6, 20, 0]
  - [23, 15.710172980681765, 1.6975747228465294, 3.3545003761975556, 0, 2342, 5, 6, 20, 0]
  - [24, 15.710172980681765, 1.4865967176537556, 3.100692501865549, 0, 2434, 6, 6, 20, 0]
  - [25, 15.710172980681765, 1.3937081967492704, 3.05187510624941, 0, 2548, 8, 6, 20, 0]
  - [26, 15.710172980681765, 1.1305535054055766, 2.7875732618269686, 0, 2624, 8, 6, 20, 0]
  - [27, 15.710172980681765, 1.3280486589815892, 2.9184694529909985, 0, 2737, 8, 6, 20, 0]
  - [28, 15.710172980681765, 1.7599280462246485, 3.2950349995757624, 0, 2833, 8, 6, 20, 0]
  - [29, 15.710172980681765, 1.666472521095738, 3.286478661735722, 0, 2941, 10, 6, 20, 0]
  - [30, 15.710172980681765, 1.2987246977736178, 2.9022204785907983, 0, 3033, 10, 6, 20, 0]
  - [31, 15.710172980681765, 1.429372258470381, 2.9352194530609355, 0, 3120, 10, 6, 20, 0]
  - [32, 15.710172980681765, 1.3428658802619455, 2.8615906374060507, 0, 3225, 11, 6, 20, 0]
  - [33, 15.710172980681765, 1.7640876112633421, 3.0119559350455645, 0, 3336, 9, 6, 20, 0]
  - [34, 15.710172980681765, 1.4127937673583109, 2.9218049454470716, 0, 3426, 10, 6, 20, 0]
  - [35, 16.633846069322246, 1.550569926169673, 3.6700340791558204, 0, 3535, 10, 6, 20, 0]
  - [36, 16.633846069322246, 1.7181646420635701, 3.1694091693717983, 0, 3622, 8, 6, 20, 0]
  - [37, 16.633846069322246, 1.3472403819941152, 3.004916191073053, 0, 3724, 10, 6, 20, 0]
  - [38, 16.633846069322246, 1.9828482617688798, 3.3918935438807063, 0, 3823, 8, 6, 20, 0]
  - [39, 16.633846069322246, 1.9480424082479693, 3.249643581030378, 0, 3930, 8, 6, 20, 0]
  - [40, 16.633846069322246, 1.5469260284201711, 3.2097242878361807, 0, 4026, 10, 6, 20, 0]
  - [41, 16.633846069322246, 1.8192544448869372, 3.4871759612125888, 0, 4128, 8, 6, 20, 0]
  - [42, 16.633846069322246, 1.2159948021876013, 2.7998540951762054, 0, 4207, 8, 6, 20, 0]
  - [43, 16.633846069322246, 1.827572601441756, 3.2744106645545745, 0, 4323, 8, 6, 20, 0]
  - [44, 16.633846069322246, 1.45015634925352, 2.9240163525443443, 0, 4414, 7, 6, 20, 0]
  - [45, 16.633846069322246, 1.700123471761957, 3.3791469644292076, 0, 4526, 8, 6, 20, 0]
  - [46, 16.633846069322246, 1.481225270245592, 2.9377141056253344, 0, 4615, 9, 6, 20, 0]
  - [47, 16.633846069322246, 1.8297854697697078, 3.4698993756385215, 0, 4711, 12, 6, 20, 0]
  - [48, 13.81197658459792, 1.4812869819212302, 3.0901191717174195, 0, 4876, 10, 6, 20, 0]
  - [49, 13.81197658459792, 1.6715647750816365, 3.324796263982226, 0, 4964, 10, 6, 20, 0]
  - [50, 13.81197658459792, 1.64015309565817, 3.1046964037425586, 0, 5068, 9, 6, 20, 0]
  - [51, 13.81197658459792, 1.3654036834771401, 2.797638305253446, 0, 5155, 7, 6, 20, 0]
  - [52, 13.81197658459792, 1.2879326493886194, 2.7418178275111345, 0, 5243, 9, 6, 20, 0]
  - [53, 14.658962764503588, 1.620406904143858, 3.3577525822607504, 0, 5304, 9, 6, 20, 0]
  - [54, 14.658962764503588, 1.695843606519989, 3.3999186890021584, 0, 5481, 7, 6, 20, 0]
  - [55, 14.658962764503588, 1.7446693898846748, 3.3403134516286705, 0, 5583, 6, 6, 20, 0]
  - [56, 14.658962764503588, 1.5836264162583928, 2.9977586206822897, 0, 5685, 7, 6, 20, 0]
  - [57, 14.658962764503588, 1.73444312000858, 3.0833831755738395, 0, 5759, 7, 6, 20, 0]
  - [58, 14.658962764503588, 1.6508234853429773, 3.1916130263851223, 0, 5849, 6, 6, 20, 0]
  - [59, 14.658962764503588, 2.2484041635595022, 3.82448539153123, 0, 5961, 7, 6, 20, 0]
  - [60, 14.658962764503588, 1.7508496299280947, 3.3641461856628694, 0, 6032, 7, 6, 20.01, 0.01]
  - [61, 14.658962764503588, 1.4034939026783146, 2.930086093583574, 0, 6172, 8, 6, 20.05, 0.08]
  - [62, 14.658962764503588, 1.8481020921717684, 3.2463525797411137, 0, 6248, 9, 6, 20.1, 0.07]
  - [63, 14.658962764503588, 1.1106902960701115, 2.645951320575298, 0, 6326, 8, 6, 19.94, 0.02]
  - [64, 14.658962764503588, 1.2931377332161509, 2.8510883221294065, 0, 6450, 7, 6, 19.87, 0]
  - [65, 14.658962764503588, 1.3280954124775366, 2.6262925275326876, 0, 6542, 8, 6, 19.91, 0]
  - [66, 14.658962764503588, 1.3500910868283629, 2.7097815929949345, 0, 6642, 6, 6, 19.93, 0]
  - [67, 14.658962764503588, 2.0104380398339656, 3.2571237209209887, 0, 6771, 7, 6, 19.97, 0]
  - [68, 14.658962764503588, 1.749345347423238, 3.5459914799506755, 0, 6825, 11, 6, 20, 0]
  - [69, 14.658962764503588, 2.1360754267538264, 3.723143310739853, 0, 6925, 8, 6, 20, 0]
  - [70, 14.658962764503588, 1.907925592710221, 3.628613169996341, 0, 7030, 10, 6, 20.01, 0.01]
  - [71, 14.658962764503588, 2.0138954586605315, 3.523002788877986, 0, 7113, 8, 6, 20, 0]
  - [72, 14.658962764503588, 2.0639287580070365, 3.4338001273091305, 0, 7230, 9, 6, 20, 0]
  - [73, 14.658962764503588, 1.3346799596054648, 3.0469384782104134, 0, 7332, 8, 6, 20, 0]
  - [74, 14.658962764503588, 1.9307459227900492, 3.5067270604900207, 0, 7411, 7, 6, 20, 0]
  - [75, 14.658962764503588, 1.462765760701766, 2.9377551739300825, 0, 7519, 7, 6, 20, 0]
  - [76, 14.658962764503588, 1.4752242965005733, 3.061127717909219, 0, 7616, 7, 6, 20, 0]
  - [77, 14.658962764503588, 1.4535169157399463, 2.914147254271992, 0, 7714, 7, 6, 20, 0]
  - [78, 14.658962764503588, 2.1577948128378384, 3.729774127851669, 0, 7815, 8, 6, 20.01, 0.01]
  - [79, 14.658962764503588, 1.6872517780582967, 3.251312831895277, 0, 7907, 8, 6, 20, 0]
  - [80, 14.658962764503588, 1.7646168703741765, 3.2356284786662215, 0, 8027, 7, 6, 20, 0]
  - [81, 14.658962764503588, 1.6900817506981705, 3.07406759474967, 0, 8112, 9, 6, 20, 0]
  - [82, 14.658962764503588, 2.171664708666036, 3.4875888664478536, 0, 8206, 7, 6, 20, 0]
  - [83, 14.658962764503588, 1.5206883978599277, 3.0389002214865815, 0, 8370, 4, 6, 20, 0]
  - [84, 14.658962764503588, 1.7695748137280438, 3.085154948159565, 0, 8461, 5, 6, 20, 0]
  - [85, 14.658962764503588, 1.8657424471824415, 3.1370008116186066, 0, 8564, 7, 6, 20, 0]
  - [86, 14.658962764503588, 1.72179599562971, 3.238004827523917, 0, 8627, 5, 6, 20, 0]
  - [87, 14.658962764503588, 1.5922160389916433, 2.8690456165527434, 0, 8764, 6, 6, 20, 0]
  - [88, 14.658962764503588, 1.6133532228992977, 2.9679033341454133, 0, 8856, 7, 6, 20, 0]
  - [89, 14.658962764503588, 2.2347764808469743, 3.760838369725487, 0, 8930, 7, 6, 20, 0]
  - [90, 14.658962764503588, 2.151331226891205, 3.8513280467570197, 0, 9025, 7, 6, 20, 0]
  - [91, 14.658962764503588, 2.133610217528519, 3.5959907609972213, 0, 9140, 6, 6, 20, 0]
  - [92, 14.658962764503588, 1.7234751071871721, 3.3340539072217448, 0, 9238, 5, 6, 20, 0]
  - [93, 14.658962764503588, 1.6727528119638992, 3.299276808617113, 0, 9338, 6, 6, 20, 0]
  - [94, 14.658962764503588, 2.0556319439465884, 3.556607197899948, 0, 9458, 8, 6, 20, 0]
  - [95, 14.658962764503588, 1.7689192238804543, 3.343173018711187, 0, 9525, 6, 6, 20, 0]
  - [96, 14.658962764503588, 1.8033683410076264, 3.305456772369307, 0, 9628, 9, 6, 20, 0]
  - [97, 14.658962764503588, 2.1363564362340046, 3.5524828372260178, 0, 9726, 10, 6, 20, 0]
  - [98, 14.658962764503588, 2.525377668516702, 3.8721306116893195, 0, 9821, 11, 6, 20, 0]
  - [99, 14.658962764503588, 1.8525602563071946, 3.254186999909946, 0, 9910, 8, 6, 20, 0]
# checksum 7ecef190cf482995
