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

rng: 8897944945169527714 9767216401358732758 3145589808709988814 14686196833910722872 14613796558489510017 4817486194199871915 8468909377641343316 3243459430608285495 4924102374928329543 13750590354290672244 14872429551471196148 4514609629841891465 11347348148653141437 5517778390856008001 2956433281158327159 3199918789340107821 16272770351325188699 18087391394556231343 18174677382568611468 5821570607315188596 13964020839156525009 10909693760940079960 4722730280357981421 2817731159577264134 12773305021780856907 5048795238555449798 4835782811770818618 2707624780644754333 9723882723107226641 5729218237755595205 6509225581963410554 10672522068662616721 14393168389135658307 687044865770713867 4113334562614642082 1204942889328199494 4567757843341925807 15015695181517496380 5482711107916002556 10751792170587269293 15777253338389902870 16522853768841568731 6864002449900610951 14140201473971038479 15540202189701739549 5664850482618989678 5901475420053345924 11550658603892117768 4268310210888393475 10399039535750569793 10032072613925323022 4704623750569453683 4712274365034466361 15610667959855371839 17440443342013999688 11106478266962612497 17641909314873380765 3084484605634404466 11177974852026686879 2313528823106290447 2404130431531562133 17785246635087915587 7985354350845385930 13566232389075937597 2212792079676265003 15030989092276626195 6904587330343250034 2815817553387278229 14170369341986272856 5887498547573284732 4383098832857680496 15124520499522836332 6725407893099456977 4691284831678243357 2266510647259203429 1096179528004629040 1662344454504579519 3691901393671538109 9548430404795284076 18303386996183654827 16572345059391178724 4588268427117538935 10419452589786056770 10095853088481831202 9065997683501062949 17479367916423298408 492150020383381074 10602070748397407494 14798825730397331775 436751002694233284 3049707773119198435 57013716220032384 6412925023487578492 18209435233278327863 6168700238867718513 10272308530149032911 2522141735278793444 12407295868750294214 6690249744416888483 17741003080709386592 5277264677836727442 4538395937158960088 11111379105963838325 2979810221262823282 8283235991928765027 17653105929054736158 15579044203953260962 14044076266801504488 4221368342619466901 7181913921363003170 2441668212361496235 9084686944645446219 16980468024289205452 2640374173679660804 3388896241146328074 10513676578963860730 13762096874136480153 17502514703173435433 18333737060784211678 15308308934189832229 15127992299963521715 10100666473964026117 90254025014069198 9411244771407324778 860445841432717125 2489329220253024903 16806654307784722350 1563725720565762869 4863387489515878112 14368130712493256578 1730580004681711621 18021207037867815020 1571823361225541071 9952541569709051124 15533977039910031772 17055825356342350719 3739865273459198711 3899972051607797222 6974334559834077420 3200971214211830958 9687262617949410834 7577686491579018650 4903667282602246454 2027529991305398120 4609522188981527336 1651002235729802439 4594351378353779783 433919316219644384 7106783376091848708 2342369905010315906 3154278709082956604 18011038502986068562 9287866901703965127 3339219826654600632 5046101239179630107 11841421255626299712 16547163493165100412 8372909229076827701 6253558721102480766 12537513406503218609 6430768936560987823 15264891835916451371 11696773492147354443 823823837333008296 6328138431484811019 5952483314633658896 11793835530725115162 9526953557352673935 17210570495871529703 13512150349826672605 18098093616139484037 7470935802220659858 9785919141509316675 18212054879293162217 10101690255009585310 15102561128945114922 4512135563001604269 1583963845124965883 6486351943707188206 139917259658150708 8972590770439507621 5933410599956307613 10648080758978671754 16627389182935147870 4724071705486781055 6294840273728180835 12194263070963012175 16567397817250951556 7040841310575918847 16492314952152122031 1776997895167987712 9050689366715180825 10354189586280017534 2665814978256428508 15195119736050682643 5327218182649643669 1318201839635394824 16153922615607749022 14808610116607590056 13199249683943579140 13645833627777213315 11764508782027316181 14977301659032870711 18399543363871950790 1505993315417655504 4523495939247434839 15107708661602949763 4922573272766257938 7870815706247804641 4065967329646325134 1649396576591438941 11709412489962429699 3530548400861026991 16387986395274389480 2222594069465355812 15704343693059469466 7671418570320136693 124022161057985833 5744635551354290940 6627773716401060471 15508318094645897174 1576564505598128284 13633223048105055402 15620745498049718330 17424646181203666730 4051595998331394607 7079716547937551041 9937850490142314520 1838061470163548596 17846382511416027898 10498847380330920752 589645632640432774 7435080720070909391 3629022878966618057 12554280835709898564 7074645902561259110 5384729845191636313 6041446969393953623 7263040773975559192 12663607025231353896 9998773702535569825 4665253173721839110 6739784518556936494 1185344753993157961 9996513546254574900 7805739720382533117 1787773791533099359 6841339556265252590 3930070342923799940 10477053885797167282 3573324625283460892 12337536887208324272 6404165517056681486 9317285774830660780 16751512542259410658 2752668657121403035 12335503418339919279 16254247055632454696 2442235888541642508 6377123848946876077 15537168404580701866 5335566634248498046 9499469822004775499 10664890340710643722 3409569530361492246 6754885756855699384 1563555218294327692 14661940554556187710 11561626814006455617 14174437557329524868 18057860334345665058 5817802255030612878 8630946890133755510 17097213585018436362 15169004478167951675 8855909187516963082 5154114376318663477 7501642253568086984 14938912478570423697 1598593796383943063 16200724163983811725 7955271211789442008 9292377381487266376 9759323972840681405 8313992641548112161 8051909360333204013 4211376336575503222 10716273008780101641 14867625177813660269 1635772213119099540 6944760045699455726 14413325749090897059 5587540886563554135 15958409676350628025 14822470807055505810 11991512406892069466 8817719418294382892 13088276736545489644 9642547640770439807 12927074775921886510 10084599953190243165 5005538911437430860 14752780565891802475 5941657677496849842 6202430470336083275 11038374473064650630 1655541983959685621 3070455127009892347 5787714334288405964 343655879986459310 13885541568128702986 14925729941805490321 243
next_genome_id: 10100
next_species_id: 23
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 13, 22], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 12, 20], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 6, 21], [13, 5, 23]]
  splits: [[0, 5, 10], [0, 6, 11], [1, 5, 7], [1, 6, 8], [2, 5, 13], [2, 6, 9], [4, 6, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4689306799722663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.955893864325956, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0727514313280051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11075422881229957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2493879758306512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17023564012526216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.762960819362734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2983350908159237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17892252231933609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28033844623100396, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.391298385750888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9108360726336027, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12767155834986577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8796281522343223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4689306799722663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.955893864325956, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41869220574248833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6107955491170864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.22523691223126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6641345391828055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16476795347674056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43444392631459233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4518728506659953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.518793896467408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2001857776863575, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.293566812752341, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0116712303658106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2493879758306512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34320245562881335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4807638108967271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5435546857023819, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.270677097008125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3333321363716478, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5685479404034753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27603347192993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.197650865439633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9040116264551318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7070698454158111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.8927111122726359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956434362219597, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0469967078587445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7031809172839623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5222998831719419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22749851680072974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.2969488071251822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012802272486337167, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3268906740933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.601607020422698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.654014258733957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34320245562881335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6418473871329728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -0.7835155088239694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012802272486337167, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.219526507453804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3429552665857538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38434094332644897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2500763712144122, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.197650865439633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6644582052341201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7181955513123887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956434362219597, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3862051661409729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5709861455132195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09362561881610842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3080742656210844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15502013306271326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15307991834400303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.2969488071251822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.043050254196357746, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18269193224057922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.380143541776386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6604250962718092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8125572223568622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.008187248376831713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0505943540482852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2220105117149548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1337077087936283, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5893707857593629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4689306799722663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42432838841809606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.955893864325956, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18269193224057922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.061974892744087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03699738277951381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2863534372374072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.885651653704814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9596244553853845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4518728506659953, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7105593938042953, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8145286861304357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1448089592819746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44877717160901787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5557140651170736, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8894175134955467, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.100571556003255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.602208124371487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5254818420085761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5557140651170736, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.9906662320167243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1089608754640918, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04746728059005199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.409645797748748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8283459824950996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7310732547049745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5560282837005881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19888710687029515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4678008575181223, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.766346226778876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8858126467017934, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13722812464194023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.389736494948683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45119055145430925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.8927111122726359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3333321363716478, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.482857424072621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1625375325298032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6730179457732204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4498371872838063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038717688887961205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0018858376237729235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.080134486591928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7149988007860202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8858126467017934, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8723415651024589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.476094079178381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7310732547049745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6620851945751576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8573236328353724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.009049668901616625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5813011064618897, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -3.313338892323567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8858126467017934, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6926213999466155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.061974892744087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.22523691223126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8402264259472525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5076685636892786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7020030435132233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4518728506659953, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.8913461970939918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20012505837880712, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8723415651024589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0852000049095936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7872039468048038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3437522934980608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6735232087284773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14813922706057492, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.482857424072621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03699738277951381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3907638292449506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6644582052341201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38942923635431037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0018858376237729235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2220105117149548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0177036639550343, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6551123388339688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1898901416304964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8579163039654073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46875152650515295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8813146862397294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2983350908159237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17892252231933609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28033844623100396, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.545287491497648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14963281446648408, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41869220574248833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.061974892744087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.22523691223126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8402264259472525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9476690004792254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43444392631459233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4518728506659953, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.518793896467408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20012505837880712, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3448122408916253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6672771912972884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49000408683834906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3907638292449506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6644582052341201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5114425163357255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5586324243347319, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5919476695298282, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13722812464194023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.061974892744087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.15913266333552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.6050963587995715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3333321363716478, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8145286861304357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5083966260752568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1966747924434165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5125625969735705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.221228554386444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8894175134955467, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13722812464194023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.389736494948683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46875152650515295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.762960819362734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17892252231933609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.391298385750888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3333321363716478, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8723415651024589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.476094079178381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7310732547049745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5560282837005881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1113210202972368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19888710687029515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3832482701057228, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -3.313338892323567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8858126467017934, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13722812464194023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5779476422252159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07835210564644851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01974531197192686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22241251938163198, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.8927111122726359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13056158400365014, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.737399852632358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.853126616168885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03699738277951381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5334869282994933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.118836746231213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0018858376237729235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4518728506659953, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.0995593536753927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20012505837880712, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10669185876277429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.100571556003255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2863534372374072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7031809172839623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5222998831719419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580629770240168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20500068595333898, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012802272486337167, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.531588250964703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2544433911117923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7580125935819888, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4130227449800215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.197650865439633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7310732547049745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19888710687029515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3832482701057228, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1181486797541815, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10669185876277429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.516083945261093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1755655839806904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34320245562881335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3415466401141884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8927111122726359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3333321363716478, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10669185876277429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11075422881229957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2493879758306512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1755655839806904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28033844623100396, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.391298385750888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5428940667481932, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12499877469214178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.061974892744087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5686424870153746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14349588937477425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6946801560805742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4518728506659953, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.8927111122726359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5585027679351167, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4689306799722663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29522220801161225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29215499163560876, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09586185133676361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.973364400308557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0295850223391294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1755655839806904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9653369605009496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9301024722022686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1089608754640918, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8723415651024589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.061974892744087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8402264259472525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7031809172839623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5455054679044764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6601853129945524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8224758839800197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29215499163560876, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6873691407550813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4689306799722663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6142289086930419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6141390468430017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8139085307167266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.955893864325956, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7536338145330936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.877213317885526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0299100484495871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3907638292449506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6644582052341201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5114425163357255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36931870773743103, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5919476695298282, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35254719355571185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.389736494948683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34320245562881335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5780296202855317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.93716225366758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012802272486337167, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4800004632117854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0060824903517358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6862323227528875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424376586632719, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956434362219597, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5324592384935558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.100571556003255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1755655839806904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2220105117149548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7580125935819888, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10669185876277429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.100571556003255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.384860299760915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4296561110800066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2220105117149548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.805881524978875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1089608754640918, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8723415651024589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.883318140979785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3998543713720496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34320245562881335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4168881533257545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0476282451257464, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.93716225366758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01636340041884149, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6259925397900723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.197650865439633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2830978114998253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.15913266333552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43444392631459233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6054842807984352, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -3.218828146664213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3735091964029531, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.044723462041046325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.523999958623119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3230051815956381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.824885077428537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07543039173406083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956434362219597, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8502167863218258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6641345391828055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7031809172839623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21463497625465724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04098294519413458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1017409119237438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29215499163560876, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8095194051355916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39708868134114506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9798473458977806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.055160192819244724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2141977756679083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464098771540359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22055155612416777, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3806962022168817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9935966710260145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03699738277951381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8402264259472525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4498371872838063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.214864818017382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6168252182285959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23785721731243617, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.0995593536753927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8858126467017934, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35254719355571185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.389736494948683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9039900817716726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12351176794941948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7031809172839623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.06883531238799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638401892146312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6516487882439566, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.2969488071251822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5586369811117609, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8723415651024589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.389736494948683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7310732547049745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34320245562881335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.149018184612362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19888710687029515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3301413988522055, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -3.313338892323567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01636340041884149, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35254719355571185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5369386136149448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8429118388213601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1608875968159547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7031809172839623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5383072123091291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5754902449895214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9833334278041471, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -2.2969488071251822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012802272486337167, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.32963895711057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.748591659003618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4944120198411617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9687174921767845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40415256556317464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3073067175612003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0193258963971337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.051164313007105444, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4082301792288816, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9807341379814596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3102986762219477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.059097369882832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9181364437268613, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6021068716642319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.933953640147916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.2485963546754568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8446717414864913, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10692525427298402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3621569343898552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.399836283973299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4423015285122948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.003354920872382, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7486792974189544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9687174921767845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20461921401026645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.748591659003618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0193258963971337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.69727346004941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.8527457789642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1409114170155508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4410179093916913, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 0.9886409628122365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6661371847769405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0433880936862523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.819108492839353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03253426067059295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3507788603116104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.940008307251842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8661472524359968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9915981680224712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2987981688610506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7591373782528964, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04773832203163102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40415256556317464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8797393023908769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452138273716965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0317623036723456, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9288311861848942, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291933791041164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4680849868254195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 3.1959168467071164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.006380310213429441, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.284245518977201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3575726913273971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 2.816161878253419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15680346806233814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.606114868891064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 2.816161878253419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9460395238313248, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.32963895711057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4680849868254195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.748591659003618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2019652657864794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 3.364938198653942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3792341728371535, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8185452498804286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4680849868254195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9235301241253462, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 2.816161878253419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2724115802781633, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09827747899682387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4944120198411617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9060929642420088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.34061373638317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0193258963971337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.49435440879143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4889456471822553, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8286400406467935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.572129674134731, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7246033164835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3304569625185001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2151381813441393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19230085079007275, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4092515615936407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.946674567472078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9603258019548033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5827748304753242, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.717674220338223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4680849868254195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.035979921477681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40415256556317464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8797393023908769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452138273716965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.9736386853689112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9357960325759311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.793426677304674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8004974384389194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.931769754375175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.156036722276824, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2627489859581043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4964832892783253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6336667853883684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.053307493566081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.392553459572488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08045898290175668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.426537162425498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 3.5779739053417225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1908654652474478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4914282472619039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.34061373638317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40996051286390356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5614621426369379, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.32963895711057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5991633721720047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8240594204606663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.748591659003618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8797393023908769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9351335539052538, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4680849868254195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.633621536866716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.67884508752787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.58757826186444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4423015285122948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5355593126526365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.523623029569874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.211885515569778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.040308908069081106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8797393023908769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3468478855737387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4423015285122948, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5946618176436544, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.32963895711057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15152554541305846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8797393023908769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452138273716965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23202693643145156, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4944120198411617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4680849868254195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4423015285122948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8839081013072385, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09827747899682387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4944120198411617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0284198895379713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.572129674134731, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.34061373638317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.558652101588188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4941488543123003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9687174921767845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8062201435976306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4861389975610746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.816161878253419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.990329480602313, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6299396145660894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4041749389529654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6735204035006959, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.32963895711057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.761212991836794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.407203592843473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9737394562221895, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 2.816161878253419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5730835325133613, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6018986669706425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8156754795380081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.955348419923815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.572129674134731, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.34061373638317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2119280507260186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4423015285122948, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4082301792288816, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.090223479733984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0462923702534332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.748591659003618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386724450816696, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2577420835566588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.339379926787136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8797393023908769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452138273716965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2037725804963257, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 2.7035679431681077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1232526881923102, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6853627452290116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43317747383068383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.002746965666419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21488869874899147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5120179929205454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0906080875175532, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2445648584757867, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09827747899682387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9687174921767845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40415256556317464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40996051286390356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452138273716965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18341447772708602, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20441842774711494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.801425999438147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1542714347405856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3264819133930614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.007007549448386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452138273716965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9889234778036655, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.5258619132912343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6430783867635754, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2450938322431937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2057142195114334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10599595297869652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12086884513973184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.85774784857431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1856566874695145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2363968984736062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.953057235132782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41818274032912384, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.004360207604230837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7611884463335439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873288211733409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7183123237396917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.518380606128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6070183860405671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1676885686671366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11289105437109248, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.32963895711057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382193514635769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0504390933055206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016671777324072323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.556916528998305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.683221990624401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.125915677422106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13100093395003776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1590272034061542, enabled: true}
species:
  - id: 0
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10060, 10065, 10079]
    representative:
      id: 9905
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.10669185876277429, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.100571556003255, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4734896266164998, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1755655839806904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.372847990297784, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.20851875479958312, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7300603571923252, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2220105117149548, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.397658037006607, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1089608754640918, enabled: true}
  - id: 20
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 91
    members: [10056, 10057, 10058, 10059, 10061, 10062, 10063, 10064, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9968
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.09827747899682387, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4944120198411617, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9687174921767845, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.572129674134731, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.34061373638317, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.40996051286390356, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0193258963971337, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4423015285122948, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8748737147774768, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4082301792288816, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 203
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3193850656343289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16861428392973782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4582968481181626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40618019939694094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2554597689695902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9666562771935867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6884040126976654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6226008860183014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8893920244736637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5243898703740884, enabled: true}
history:
  - [0, 1.2141968702230628, 0.03508520021735688, 0.1550881721579774, 0, 59, 1, 6, 10, 0]
  - [1, 1.2141968702230628, 0.09995051698490098, 0.22523829650320917, 0, 100, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.19465789193687588, 0.33776663545240904, 0, 203, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.28089742000111145, 0.34476651933000646, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.36806982482170947, 0.45084560496495807, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.48622102723581917, 0.5270165548343004, 0, 500, 2, 6, 10, 0]
  - [6, 1.6898265817498626, 0.6515590871408132, 0.5547693609961964, 0, 600, 2, 6, 10, 0]
  - [7, 1.6898265817498626, 0.6553016308740679, 0.6164866562054315, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 1.6898265817498626, 0.5709896323468063, 0.4981152378602671, 0, 800, 2, 6, 10, 0]
  - [9, 1.6898265817498626, 0.5844890269157739, 0.5367624087379779, 0, 900, 1, 6, 10, 0]
  - [10, 1.6898265817498626, 0.624841761916339, 0.5646129627241229, 0, 1000, 1, 6, 10, 0]
  - [11, 1.6898265817498626, 0.6302741767073543, 0.531911291215248, 0, 1100, 1, 6, 10, 0]
  - [12, 1.6898265817498626, 0.7268079786886483, 0.6047206711327142, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6898265817498626, 0.725158875135729, 0.5379119210972376, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 1.6898265817498626, 0.6517164019484386, 0.5285492596056501, 0, 1400, 1, 6, 10, 0]
  - [15, 1.6898265817498626, 0.5766685470073241, 0.475670324096755, 0, 1500, 1, 6, 10, 0]
  - [16, 1.6898265817498626, 0.5803527795966655, 0.48276340614462543, 0, 1600, 1, 6, 10, 0]
  - [17, 1.6898265817498626, 0.6137110289634795, 0.5192479472418026, 0, 1700, 1, 6, 10, 0]
  - [18, 1.6898265817498626, 0.5310220491300629, 0.5001849779036193, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.50009308538711, 0.46737429918313955, 0, 1900, 1, 6, 10, 0]
  - [20, 1.6898265817498626, 0.5012522605978724, 0.4954060737608048, 0, 2000, 2, 6, 10, 0]
  - [21, 1.6898265817498626, 0.5555587711897245, 0.4665379656829798, 0, 2100, 2, 6, 10, 0]
  - [22, 1.6898265817498626, 0.6929144048086564, 0.5879051054754076, 0, 2200, 1, 6, 10.02, 0.02]
  - [23, 1.6898265817498626, 0.8257191752243697, 0.5995944570037454, 0, 2300, 1, 6, 10, 0]
  - [24, 1.6898265817498626, 0.6341511536978149, 0.637826018918196, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 1.6898265817498626, 0.7671462676775671, 0.6197240677525309, 0, 2500, 1, 6, 10.05, 0.07]
  - [26, 1.6898265817498626, 0.5582646019421713, 0.5372846448654909, 0, 2600, 1, 6, 10.11, 0.12]
  - [27, 1.6898265817498626, 0.8058456652350824, 0.5859913754864637, 0, 2700, 1, 6, 10.04, 0.14]
  - [28, 1.6898265817498626, 0.7185056197373065, 0.623857305950631, 0, 2800, 1, 6, 9.74, 0]
  - [29, 1.6898265817498626, 0.6864412461757123, 0.6326372214728005, 0, 2900, 1, 6, 9.67, 0]
  - [30, 1.6898265817498626, 0.7322102705780932, 0.5988534631790469, 0, 3000, 1, 6, 9.46, 0]
  - [31, 1.6898265817498626, 0.8511801517330485, 0.6206949640409296, 0, 3100, 1, 6, 9.39, 0]
  - [32, 1.6898265817498626, 0.6858967027565296, 0.5829379232307709, 0, 3200, 1, 6, 9.26, 0]
  - [33, 1.6898265817498626, 0.6670390385590317, 0.5887462056743247, 0, 3300, 1, 6, 9.16, 0]
  - [34, 1.6898265817498626, 0.6641502668359274, 0.6370270213797974, 0, 3400, 1, 6, 9.17, 0]
  - [35, 1.6898265817498626, 0.7535367740670713, 0.6809029597087903, 0, 3500, 1, 6, 9.23, 0]
  - [36, 1.6898265817498626, 0.6252216512143044, 0.6261247487756563, 0, 3600, 1, 6, 9.27, 0]
  - [37, 1.6898265817498626, 0.7408246854387758, 0.5958381369710739, 0, 3700, 1, 6, 9.26, 0]
  - [38, 1.6898265817498626, 0.6822507991601232, 0.5772416714363818, 0, 3800, 2, 6, 9.3, 0]
  - [39, 1.6898265817498626, 0.5129219883976327, 0.551812240880888, 0, 3900, 2, 6, 9.33, 0]
  - [40, 1.6898265817498626, 0.5741143063121622, 0.6000129380571689, 0, 4000, 2, 6, 9.43, 0]
  - [41, 1.6898265817498626, 0.5630862921229154, 0.6104424099830362, 0, 4100, 2, 6, 9.53, 0]
  - [42, 1.6898265817498626, 0.739123174755571, 0.6845468891499012, 0, 4200, 1, 6, 9.22, 0]
  - [43, 1.6898265817498626, 0.7300297379366885, 0.6137847523776132, 0, 4300, 2, 6, 9.22, 0]
  - [44, 1.6898265817498626, 0.5781961972932386, 0.5796010323823754, 0, 4400, 2, 6, 9.35, 0]
  - [45, 1.6898265817498626, 0.6921529971143235, 0.6393910520913801, 0, 4500, 1, 6, 9.25, 0]
  - [46, 1.6898265817498626, 0.8490575609277622, 0.6456986780273425, 0, 4600, 1, 6, 9.32, 0]
  - [47, 1.6898265817498626, 0.8160967285145526, 0.6775146146430437, 0, 4700, 1, 6, 9.34, 0]
  - [48, 1.6898265817498626, 0.8264921316703936, 0.6881484015333241, 0, 4800, 1, 6, 9.3, 0]
  - [49, 1.6898265817498626, 0.7305243521838866, 0.6205947798507926, 0, 4900, 1, 6, 9.35, 0]
  - [50, 1.6898265817498626, 0.8455419339856087, 0.6408204278128442, 0, 5000, 1, 6, 9.27, 0]
  - [51, 1.6898265817498626, 0.7576256227614975, 0.6483912885994498, 0, 5100, 1, 6, 9.22, 0]
  - [52, 1.6898265817498626, 0.8239965977532784, 0.6805001257969711, 0, 5200, 1, 6, 9.23, 0]
  - [53, 1.6898265817498626, 0.8600267806457643, 0.6715874367520339, 0, 5300, 1, 6, 9.24, 0]
  - [54, 1.6898265817498626, 0.8349534941034684, 0.6362946082876852, 0, 5400, 1, 6, 9.31, 0]
  - [55, 1.6898265817498626, 0.8291397572179888, 0.6844028907848738, 0, 5500, 1, 6, 9.38, 0]
  - [56, 1.6898265817498626, 0.7565161123275214, 0.6257346853264826, 0, 5600, 1, 6, 9.24, 0]
  - [57, 1.6898265817498626, 0.813888308983829, 0.6650125882983597, 0, 5700, 1, 6, 9.2, 0]
  - [58, 1.6898265817498626, 0.7831961832150452, 0.7232255015873154, 0, 5800, 1, 6, 9.3, 0]
  - [59, 1.6898265817498626, 0.8757818076017244, 0.7159103705181475, 0, 5900, 1, 6, 9.43, 0]
  - [60, 1.6898265817498626, 0.8187072162656809, 0.6607875451800552, 0, 6000, 1, 6, 9.41, 0]
  - [61, 1.6898265817498626, 0.7992879657114332, 0.6868465423422631, 0, 6100, 1, 6, 9.41, 0]
  - [62, 1.6898265817498626, 0.6991007062220821, 0.6430701178075307, 0, 6200, 2, 6, 9.28, 0]
  - [63, 1.6898265817498626, 0.6427460225021672, 0.6376272688176428, 0, 6300, 2, 6, 9.19, 0]
  - [64, 1.6898265817498626, 0.8396386554902645, 0.6939828072754556, 0, 6400, 1, 6, 9.09, 0]
  - [65, 1.6898265817498626, 0.7875101856853735, 0.6936096819724086, 0, 6500, 2, 6, 9.25, 0]
  - [66, 1.6898265817498626, 0.8576971078873347, 0.7141634027267977, 0, 6600, 2, 6, 9.26, 0]
  - [67, 1.6898265817498626, 0.6968100300936291, 0.6652706655212582, 0, 6700, 2, 6, 9.23, 0]
  - [68, 1.6898265817498626, 0.8375561722150112, 0.6985157392183848, 0, 6800, 1, 6, 9.32, 0.01]
  - [69, 1.6898265817498626, 0.9328682824307936, 0.6757095434611661, 0, 6900, 2, 6, 9.41, 0]
  - [70, 1.6898265817498626, 0.9867581113120789, 0.6874584298394825, 0, 7000, 2, 6, 9.3, 0]
  - [71, 1.6898265817498626, 0.9842122230432608, 0.6760001673449781, 0, 7100, 1, 6, 9.83, 0]
  - [72, 1.6898265817498626, 0.8341122600602374, 0.7094486484241737, 0, 7200, 3, 6, 9.4, 0]
  - [73, 1.6898265817498626, 0.8178684685575918, 0.6579507653517757, 0, 7300, 1, 6, 9.38, 0]
  - [74, 1.6898265817498626, 0.8867451903738877, 0.6997741681880852, 0, 7400, 2, 6, 9.39, 0]
  - [75, 1.6898265817498626, 0.7363726840115118, 0.6422998287461167, 0, 7500, 3, 6, 9.39, 0]
  - [76, 1.6898265817498626, 0.7589160920706197, 0.6821608724464787, 0, 7600, 3, 6, 9.13, 0]
  - [77, 1.6898265817498626, 0.6575538988863906, 0.6509975326034128, 0, 7700, 3, 6, 9.19, 0]
  - [78, 1.6898265817498626, 0.6964024315028309, 0.6717976208542739, 0, 7800, 1, 6, 9.37, 0]
  - [79, 1.6898265817498626, 0.967151324143816, 0.6705472152942253, 0, 7900, 3, 6, 9.27, 0]
  - [80, 1.6898265817498626, 1.008960036188099, 0.6699910531520756, 0, 8000, 3, 6, 9.46, 0]
  - [81, 1.6898265817498626, 0.9426422455918262, 0.696615394982719, 0, 8100, 3, 6, 9.44, 0]
  - [82, 1.6898265817498626, 0.8206612027991409, 0.7166355087650498, 0, 8200, 2, 6, 9.74, 0]
  - [83, 1.6898265817498626, 0.8026278952841747, 0.6446951242743624, 0, 8300, 2, 6, 9.79, 0]
  - [84, 1.6898265817498626, 0.9404142120560521, 0.6439013350788116, 0, 8400, 2, 6, 9.95, 0.01]
  - [85, 1.6898265817498626, 0.8949247190362491, 0.6670926822899688, 0, 8500, 2, 6, 9.88, 0]
  - [86, 1.6898265817498626, 0.7331284691027978, 0.6543597468228617, 0, 8600, 2, 6, 9.9, 0.01]
  - [87, 1.6898265817498626, 0.8423844485965017, 0.666558632300741, 0, 8700, 2, 6, 9.66, 0]
  - [88, 1.6898265817498626, 0.6971666346933324, 0.672438102997556, 0, 8800, 2, 6, 9.61, 0]
  - [89, 1.6898265817498626, 0.8286832284768909, 0.7024210827202636, 0, 8900, 2, 6, 9.71, 0]
  - [90, 1.6898265817498626, 1.0243584420389964, 0.6537677233683648, 0, 9000, 2, 6, 9.66, 0]
  - [91, 1.6898265817498626, 0.9829141691130701, 0.6979735089969785, 0, 9100, 3, 6, 9.62, 0]
  - [92, 1.6898265817498626, 0.8862897823231423, 0.6654875711107077, 0, 9200, 3, 6, 9.25, 0]
  - [93, 1.6898265817498626, 0.8368469889212778, 0.6454930464136691, 0, 9300, 2, 6, 9.24, 0]
  - [94, 1.6898265817498626, 0.7574263240962251, 0.6011154063263933, 0, 9400, 3, 6, 9.26, 0]
  - [95, 1.6898265817498626, 0.6848444816001528, 0.5944878154913338, 0, 9500, 3, 6, 9.29, 0]
  - [96, 1.6898265817498626, 0.7322824923434375, 0.6376322051141764, 0, 9600, 2, 6, 9.58, 0]
  - [97, 1.6898265817498626, 0.873774584983265, 0.6397253147370596, 0, 9700, 3, 6, 9.54, 0.01]
  - [98, 1.6898265817498626, 0.7297863798704796, 0.5562227383622291, 0, 9800, 3, 6, 9.55, 0]
  - [99, 1.6898265817498626, 0.7336470878535285, 0.5528803841933546, 0, 9900, 2, 6, 9.48, 0]
# checksum f36ba3dd57bec3f3
