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

rng: 4812065369383698164 2932043139903552265 12228386059410603478 628308069738447978 10571295296646757678 1333713283988318556 6726884468423393611 7591813610337801668 12079423398919769036 5064894911049901316 1212403943839841171 11321255942744661281 2534809653748803350 11495244990415777752 15227101269819395435 7730751722827391420 7696642279678283580 12509423995658120873 9667588472847272830 14573051657918118177 5760986627065465360 16106077454432532385 1026122826230259639 14870101628433361268 3444541144111753494 9390925743581036367 16198046749475788013 6643397818290476958 13902121075124186261 5486392227638198764 2531562485844946303 10312576758268842900 4675983130405865605 4804212476930711203 746882461148226212 11780688016369699870 7280329166915339113 2997654813007145101 16538399152882258597 4740132758207395186 12032975655397435026 12290594614605661829 1382821937415358577 829727312602235606 17215244979593670608 15517918234565505249 4224827182435539786 4696092636206851475 7299151133729226656 2105466482639867392 14850506410642081787 5536221174210758333 13288983546934350721 1220092918692061587 13251527647710101746 17510107336054896229 4104423894787183881 10071601439171893632 62238106905973681 8769767817000971075 8368667739876916233 4042605473515273696 5014851339841822305 2810388983244485922 14925057302155473775 6491254512739065213 6679783694565194394 14848205945352612008 147715062748915455 9837980537917417275 18172620558179262245 5778676741100304149 6585411041225377767 15384322318028809679 7057359942838130671 6176335529976356526 17347470271876483306 9861928348656576350 1584592644537248533 1273885834996182600 1867678494211487281 17872105774783554675 9477110658776938614 639080905820074771 618213447744800069 5987128332184067404 12217737625926517761 15418500476611981235 13314907225632903527 13350659902653230296 13657377451948560935 1246209351757365051 14065415703781036288 2245265071683025793 6225288726750894715 6256961392285788179 9949549931695657558 689723728079140412 18304640920371514483 14138352040129140844 2522365013873052608 17084840322758276889 3465362045258790770 2520097500523697892 3843395199315877793 7522288964181188494 7668461600750721395 1716005157534084923 5768467401467853349 1548308176786462547 3127918805187657071 12724476725966822167 11114603964825858680 10390636063197328707 14200287031399408074 10844546400472171723 12811211535674767271 16771265382906738181 15581609426127676185 11117935023132150227 4635677275325363391 10208229435792754300 3007203392004753616 1762708832999236309 1380471205614101097 16562267046538623778 16145824560604532526 14027338013692020492 11352834641389817701 2897170087725026725 7597155458927973949 3846720265786853679 15348916510094395015 17193702761869592194 2043754911575236133 17055174190080629611 13844463511830288018 16587487416608449466 15490411306001036795 1926414871374274218 9301292628029097159 2683081975230233612 5439865892255002591 3868110384317844636 18243889848982955546 7268283616203880617 16902106333581478042 18361630916047898899 5800851282170983986 4560561549179888914 17872639361699654796 8787645659574362601 13692226476093428692 1423526965503508600 7965771692656592804 6798882102987189316 5852564675553205141 6168287867453980079 14525876571407509875 1317536585423709942 12044192638875261943 10816738095350591803 6555466945824334277 8880932608416913276 17951253991083374896 994898684683783867 10166356975914816638 17366362573213456855 11694134644737269477 10836184426505363361 8105055750761731206 13932528976474085831 9435426765412605058 17671818331471468931 13080035526212724739 3632368060597963522 3804223147043337222 471372937082703467 12215748357533372404 10141304999682872368 1748664536432058393 10716004509310436027 12708225671318954308 2146674582817370391 5903469527418699473 2402914521145330951 16614893607742276681 16457867997118570915 3563036912417408579 979052904357877612 9465887260575136004 18313033776435773861 16637488576690139114 3068565967180648417 2145000949209453196 14038621643498924462 12547780292584515763 7446798673825962706 4802848286764507762 15956198064160004702 6515191852105761735 74602343611283983 11302817016812084471 13338536627455480819 18315018603637175665 9267820621320503160 8839922689675223695 16868731228807121392 17541565721597562731 14054827756519565469 17172637758257657095 14875443397731574479 13365532496196956092 18211028247721803428 1606401843031480300 7203286213614482454 14446336567076321423 5568215078025189558 10903380897317938924 10725217179279842862 13504032893688062505 2210903170735348129 6549272141000472143 13227929229526195583 7529367065560456742 4033825256259135888 8518049687343225038 3830573749453607818 387349668039785711 10712491937048823675 1389012803648574418 15014781838195333282 14819447654868636113 15228236124877795797 8448363712690529678 8149941581745221275 4621297214079517523 13982121279887227912 11052914012002926896 4792813372833611922 17854463480247763555 15374638106324628150 8080213155578253346 709977483955342611 3723011067356680003 12984314684970743857 3221375057168433520 17668125876689642138 15524522246294316702 66415800109721536 4666588042586248509 1101172212084649712 17711789148396922573 1329433006652414930 77357197134628993 8496654429535146680 3868113977090247265 10369002337265414268 13949245908944578576 9934314638094508818 4004212633349835394 14974601829525713461 5738224946384942402 4301037621784289602 1794288387761016596 3163625909815519785 10285692616555193000 9114025329482963655 3075397766841181137 14595144338474731718 17915441657856636756 15744208414277195492 5967771495409980371 11733309522580052355 11658627570000344551 259713719395055727 10523315739112631628 1209932764157372140 1199720571128927863 14551105668492808474 9728406113671487696 15198658075156010924 3559727546689969535 18145886640818993428 8055568284991196643 13957857861705342626 17929139910542918250 15284125181436216649 5372378491546502068 17545924135751532780 1788511164352374710 6310446110470841837 9097736031332192524 12933906276075879681 4751534423246273853 14214597966138362373 12034576801628652810 8444618533800108689 3210212269459847777 3899181041480670267 870644367531413047 17057002220617889952 7115463500418580533 15312752339427115782 12288869279286755244 16078989993050549976 12624163822494252847 16397510175651865319 16512510023544971107 6265190269018501962 450383394124902830 7802975408575910718 254
next_genome_id: 10100
next_species_id: 28
threshold: 6
innovations:
  next_node: 13
  next_innovation: 23
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 12, 22], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 9, 14], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 8], [1, 6, 10], [2, 6, 7], [3, 5, 12], [3, 6, 11], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9252042599167793, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7426465422561244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4152751314139655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5682840255718837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4715159351196505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8614788679286163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07623344431516754, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.4748758065704408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4571996526680448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.274208560158975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6013295709092337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16556447345781988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9259489736960356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7767462705555234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.660081157085788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9064918028979507, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.730880397985341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4575650469543981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011312643094974817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9813664393773047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5030492247545553, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4099722442951403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4062886932674792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8268094313319532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.976575848419431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9590424538800696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.579995043195876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5958112262014033, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9755673462087269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.013504310659625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9149022930647748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7274243156491911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9633916462474684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9805786042770763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45684990518177926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0337560452506582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2818741295221827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5240961665320882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801114422379137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.932271705713968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2027306424555535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.6121676881198628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1633491652691632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41985845748017936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5748882026481081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.24750407687368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8268094313319532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1300737081041574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9590424538800696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41985845748017936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9150855832251499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5716775049137721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5871412785681929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7223963008044693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1531964951993885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6872655069067998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7878728218753634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5869620485189311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053257956336967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5165958670539397, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08510351218725384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9059154312895823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2925414133648243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.584373735206288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07293273794499333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2925414133648243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6828439350211486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2925225464040335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1551056337353836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7359516703919828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.947422109655052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9593290918855801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0624788675289178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07293273794499333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2888140800423558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.13353444855899987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2822228754145185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2970511521972048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15226715641460406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9426466557601048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9919506447229358, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.422039487806783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1153323064261078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6346143711741292, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.849230179463891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9153442796495361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1460180036095335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5467236318527067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.336194390135623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9190785939843846, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8678205897208158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9633916462474684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057017059932431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.258312596498461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9549496642354657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0670853312361358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1587052033788505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4904071678353565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08845926475647281, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.10246775002475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7099011962820952, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15306332987966498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9335815588230931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41985845748017936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5748882026481081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.24750407687368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1850511301926496, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7685054925021644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.151980504935342, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7469881356487194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6899052274522518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2723235316624981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7719047205677383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.768043033780446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4715631704059309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21064680505381894, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2811923919023518, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.8678205897208158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5112164949627659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.274208560158975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6279734010822018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8163666580918842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.258312596498461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48699652423579776, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.8678205897208158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5016686500539524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.076771179161463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.028963251960524294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1928428153053483, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8083509714089607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15306332987966498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41985845748017936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5748882026481081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.24750407687368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1850511301926496, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20080909040012362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6068227833814346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2802678718639777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3188204718691312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5949616307947354, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06432837234341648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9392140039289482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950531545688362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23814502189648246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5748882026481081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7405146378318235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2976848980258429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1850511301926496, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6946431158970355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.0635467854066905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16116269932353977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3326580178172047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1460180036095335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9410598905512817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7274243156491911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4178262003099005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16556447345781988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.150063020151195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7767462705555234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6946431158970355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16886171300361016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2565162930665232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6899052274522518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8953329239161516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3725071245924965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2569607836152608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.281940467008321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11584755043340184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17703417862176307, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2999749753276182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7076125772757369, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36703108121137606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.821768757506761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057017059932431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.258312596498461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1928428153053483, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8433438079774975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0670853312361358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2685711901550876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6828439350211486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7470637092257539, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05815896353129202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8013894825408074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3725071245924965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36420086187719425, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332256788047908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015009492369657096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5445732582478655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2606399361927953, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.2053771189301099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5682840255718837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.765824153771649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5307133946985338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8658918663929722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6800083775954509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0162373873423045, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6324672972500904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0690473459661245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0925975705345734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5679377788136966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2061700006001541, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9765508732245081, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08448394530243408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5814840676716471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6670164461441502, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12602158863336252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9808303952505584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1300737081041574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5035684650436134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4571996526680448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0342661392636205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6013295709092337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.468529866626997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7767462705555234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8804645838046374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4549234759172376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2780594521902584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.587511812489528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7470637092257539, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8268094313319532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06495367955013479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5352639755336792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2447743028807943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1463099101713523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2936709959444993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1066133017662136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2903260105341294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0555506263443504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2062407353168663, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8268094313319532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1300737081041574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9590424538800696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14791788278809387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2857004207432523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7020555845256324, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8175643506361352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6853804946716604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.270604220537401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1486251646989252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9190785939843846, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8607366782048059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4482961187437459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7685054925021644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5993594986794366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6775488989881797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.978391228196847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7962656103244528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2822228754145185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8013894825408074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3672125265350793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9426466557601048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0867470764744897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7473787058295617, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.6450131087556459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7388656986792499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6590637949615333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6775488989881797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4204618963640496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27146670753878843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431455139751902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5869620485189311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2701759229720408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9593290918855801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.030632778278654405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2115428549111478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3135780478967507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2565162930665232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13207416375818304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3725071245924965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4918865726542093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7561499892992364, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5893790852029273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6197674135252536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21648725788045775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.18965400397737048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.710908703138539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47370290362487316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6346143711741292, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7685054925021644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9436837307846115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9425558692173127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5853356325343642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4586654468774114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.190215682145416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.531032276650878, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5639143245008094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9590424538800696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.336194390135623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9190785939843846, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5240961665320882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2565162930665232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13207416375818304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057017059932431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.258312596498461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4918865726542093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6180940377174751, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2432933814925797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.371476659390746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.274208560158975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3844424309572454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16556447345781988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7767462705555234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8692498419872168, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8607366782048059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08028402929890421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4700002424851167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9085074137326316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5486520764517142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4254277035573995, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.578565178387822, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7685054925021644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.057497582105267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5628426931171358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6775488989881797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0542280454591935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.978391228196847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3973617963084576, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01879784840905796, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.17934290107007345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4571996526680448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6109233573110209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49382534130961075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3978158527702567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7874814042400785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.24750407687368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2124374433057135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1850511301926496, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16634694238340075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7993440535236499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9075328717450468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9590424538800696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9523932598319016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.034560100136559746, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9279765669078709, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8823230949633154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5189760837464643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1965358232149337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.117547019599729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07955880344198452, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9521373600351013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.274208560158975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7767462705555234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9335865556219018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.168667060003953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5286697938314009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1531964951993885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7274243156491911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30636273665993774, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4571996526680448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6013295709092337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.147441595277096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2354259105892231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9593290918855801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12443895546087536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9633916462474684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6899052274522518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7647090627238103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5982954734080739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4959028625200676, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15650482037287028, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.8678205897208158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1513423771874245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6775488989881797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057017059932431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.978391228196847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1352644030431362, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04615164567593216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07293273794499333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20342078094160998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2925414133648243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0929500942601065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21512439008675788, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.311746509201184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7817941478268344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8845196306923941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5918324099056527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.067007523709816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46727318722630556, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8607366782048059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5869620485189311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1991072359815993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6647939073632745, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.3036318703966927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04615164567593216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9089366261228612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.952983594756595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9103246146543755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44720673413252765, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8938582599536615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.636814090789608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9593290918855801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.890157720269452, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.311746509201184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08650627617290434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43046510311384867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8183018011633583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.016040256629339833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9476175906425763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9887165458842065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3451143131865806, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.9308680063628454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5830806083477018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9805786042770763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.318637041111923, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1109023165045943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9771327083024306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8258006492154801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3347808414111839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0675735784547182, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5458132547473735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5154602451316401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8007862257036875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26962891110097353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.117713196110194, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8268867194633022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5112164949627659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.225014566323831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8247048633304301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1300737081041574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1382426817827977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3034608520052695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.000633015630672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08266358937962362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6197674135252536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.024755990877922907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.12443895546087536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8404283375410366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8268094313319532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9185461086918223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5454424511754217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6946431158970355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8513833353494102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3725071245924965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4918865726542093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6180940377174751, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6324672972500904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3754878101572312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9284266377717194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.117713196110194, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9444203887745197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12995398401064218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08521568437010496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.464012434236276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6494759240918058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0166152268908346, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5742796648909277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1300737081041574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6197674135252536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4829779482648964, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0372340751985607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0929500942601065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9877163352825546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3908261106424655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2130540941863926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.117713196110194, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9742974384419161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04615164567593216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7299591813779335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3538034729528945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7274243156491911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4170684532496352, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7021018826221017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6846437212168603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.336194390135623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0627241518178665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1460180036095335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1635433670807052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7274243156491911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057017059932431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332256788047908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5639051979861371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9190785939843846, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
species:
  - id: 0
    best_fitness: 0.01122446166626749
    last_improved: 23
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9914
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.12443895546087536, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9633916462474684, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6899052274522518, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7647090627238103, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5982954734080739, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
champion:
  fitness: 0.01122446166626749
  generation: 23
  genome:
    id: 2385
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
history:
  - [0, 1.0536635950749549e-132, 1.0536635950749549e-134, 1.0483820400361766e-133, 0, 86, 1, 6, 10, 0]
  - [1, 1.0536635950749549e-132, 1.0536635950749549e-134, 1.0483820400361757e-133, 0, 100, 1, 6, 10, 0]
  - [2, 5.461089904921308e-23, 5.461089904921308e-25, 5.433715848306484e-24, 0, 282, 1, 6, 10, 0]
  - [3, 5.461089904921308e-23, 5.461089904921308e-25, 5.433715848306467e-24, 0, 300, 1, 6, 10, 0]
  - [4, 5.461089904921308e-23, 5.461468205855052e-25, 5.4337120592748775e-24, 0, 400, 1, 6, 10, 0]
  - [5, 2.8663164913812944e-22, 3.412425481873425e-24, 2.897854168443837e-23, 0, 565, 1, 6, 10, 0]
  - [6, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 600, 1, 6, 10, 0]
  - [7, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 700, 1, 6, 10, 0]
  - [8, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 800, 1, 6, 10, 0]
  - [9, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 900, 1, 6, 10, 0]
  - [10, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1000, 1, 6, 10.01, 0.01]
  - [11, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1100, 1, 6, 10, 0]
  - [12, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1200, 1, 6, 10, 0]
  - [13, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1300, 2, 6, 10, 0]
  - [14, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1400, 2, 6, 10, 0]
  - [15, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1500, 1, 6, 10, 0]
  - [16, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1600, 2, 6, 10, 0]
  - [17, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1700, 2, 6, 10.01, 0.01]
  - [18, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1800, 1, 6, 10.02, 0.02]
  - [19, 6.110871412763339e-22, 8.977187926077474e-24, 6.689739951708993e-23, 0, 1999, 2, 6, 10.01, 0.05]
  - [20, 6.110871412763339e-22, 6.110871412763339e-24, 6.080240285473532e-23, 0, 2000, 3, 6, 9.93, 0.01]
  - [21, 6.110871412763339e-22, 6.110871412763339e-24, 6.080240285473532e-23, 0, 2100, 1, 6, 9.94, 0]
  - [22, 3.6618185347640616e-11, 3.6618185348251703e-13, 3.643463439053795e-12, 0, 2278, 2, 6, 9.69, 0]
  - [23, 0.01122446166626749, 0.00011224461702885677, 0.001116819834585297, 0, 2385, 1, 6, 9.54, 0]
  - [24, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2400, 2, 6, 9.88, 0]
  - [25, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2500, 2, 6, 9.77, 0]
  - [26, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2600, 3, 6, 9.72, 0]
  - [27, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2700, 2, 6, 9.39, 0]
  - [28, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2800, 3, 6, 9.38, 0]
  - [29, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2900, 1, 6, 9.45, 0.01]
  - [30, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3000, 2, 6, 9.45, 0.05]
  - [31, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3100, 3, 6, 9.46, 0.08]
  - [32, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3200, 2, 6, 9.32, 0.03]
  - [33, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3300, 3, 6, 9.37, 0]
  - [34, 0.01122446166626749, 0.00011224461666267494, 0.0011168198346220984, 0, 3400, 1, 6, 9.24, 0]
  - [35, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3500, 2, 6, 9.47, 0]
  - [36, 0.01122446166626749, 0.00013334417261995628, 0.001134294430367548, 0, 3600, 1, 6, 9.58, 0]
  - [37, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3700, 1, 6, 9.73, 0]
  - [38, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3800, 2, 6, 9.6, 0]
  - [39, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3900, 1, 6, 9.63, 0]
  - [40, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4000, 2, 6, 9.59, 0]
  - [41, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4100, 1, 6, 9.62, 0.01]
  - [42, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4200, 2, 6, 9.6, 0.02]
  - [43, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4300, 2, 6, 9.51, 0]
  - [44, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4400, 1, 6, 9.48, 0]
  - [45, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4500, 1, 6, 9.46, 0]
  - [46, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4600, 2, 6, 9.33, 0]
  - [47, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4700, 1, 6, 9.43, 0]
  - [48, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4800, 3, 6, 9.35, 0]
  - [49, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4900, 3, 6, 9.45, 0]
  - [50, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5000, 1, 6, 9.44, 0]
  - [51, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5100, 1, 6, 9.47, 0]
  - [52, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5200, 1, 6, 9.33, 0]
  - [53, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5300, 1, 6, 9.3, 0]
  - [54, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5400, 1, 6, 9.34, 0]
  - [55, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5500, 1, 6, 9.47, 0.01]
  - [56, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5600, 1, 6, 9.44, 0]
  - [57, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5700, 1, 6, 9.53, 0]
  - [58, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5800, 1, 6, 9.39, 0]
  - [59, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5900, 1, 6, 9.25, 0]
  - [60, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6000, 2, 6, 9.33, 0]
  - [61, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6100, 3, 6, 9.35, 0]
  - [62, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6200, 3, 6, 9.32, 0]
  - [63, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6300, 1, 6, 9.4, 0]
  - [64, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6400, 2, 6, 9.46, 0]
  - [65, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6500, 3, 6, 9.44, 0]
  - [66, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6600, 1, 6, 9.39, 0]
  - [67, 0.01122446166626749, 0.00011224461666268978, 0.0011168198346220954, 0, 6700, 3, 6, 9.39, 0]
  - [68, 0.01122446166626749, 0.00022448923332534982, 0.0015714246332774475, 0, 6800, 4, 6, 9.52, 0.01]
  - [69, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6900, 2, 6, 9.47, 0]
  - [70, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7000, 1, 6, 9.45, 0]
  - [71, 0.01122446166626749, 0.00022448923332534982, 0.0015714246332774475, 0, 7100, 1, 6, 9.41, 0]
  - [72, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7200, 1, 6, 9.5, 0]
  - [73, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7300, 1, 6, 9.55, 0]
  - [74, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7400, 2, 6, 9.53, 0]
  - [75, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7500, 1, 6, 9.56, 0]
  - [76, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7600, 1, 6, 9.51, 0]
  - [77, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7700, 1, 6, 9.59, 0]
  - [78, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7800, 1, 6, 9.6, 0]
  - [79, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7900, 1, 6, 9.42, 0]
  - [80, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8000, 1, 6, 9.61, 0.01]
  - [81, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8100, 1, 6, 9.38, 0]
  - [82, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8200, 1, 6, 9.45, 0]
  - [83, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8300, 1, 6, 9.52, 0]
  - [84, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8400, 1, 6, 9.64, 0.01]
  - [85, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8500, 1, 6, 9.91, 0.04]
  - [86, 0.01122446166626749, 0.00011224463633176294, 0.0011168198326452958, 0, 8600, 1, 6, 9.86, 0.04]
  - [87, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8700, 1, 6, 9.91, 0]
  - [88, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8800, 1, 6, 9.89, 0]
  - [89, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8900, 1, 6, 9.83, 0]
  - [90, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9000, 1, 6, 9.73, 0]
  - [91, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9100, 1, 6, 9.73, 0]
  - [92, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9200, 1, 6, 9.71, 0]
  - [93, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9300, 1, 6, 9.69, 0]
  - [94, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9400, 1, 6, 9.64, 0]
  - [95, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9500, 1, 6, 9.66, 0]
  - [96, 0.01122446166626749, 0.00011224461666759335, 0.0011168198346216073, 0, 9600, 1, 6, 9.6, 0]
  - [97, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9700, 1, 6, 9.66, 0]
  - [98, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9800, 2, 6, 9.62, 0]
  - [99, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9900, 2, 6, 9.43, 0]
# checksum fnv1a64 d85298c59900ec28
