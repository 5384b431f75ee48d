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

rng: 12266046710805038211 6180599895255215814 14901621649414212626 6769425794694335329 1496216120340710394 1093614368954876489 10235730706732564056 3619636704281689242 13275411307516229990 13335710188599922410 13582701516394329421 15830595005885414192 3866836369353818221 18175490932386592345 8658146577352201908 1297093597794919519 6785220697351662022 14733365554814208971 7868193350371981490 11320150997371747619 6630090798918708260 12095969819063244541 14254976262399752935 13297496059566411245 7283047184146944828 17462246078224515881 9259630928415471832 8717125496081088659 12452038928410926551 6099067315747267671 17928817199368721465 4002036775400921287 13115129349368928299 17345752444561699706 17832361773348679574 13216322198676478100 3585059018619911821 13967035941506124114 2890228086015993100 6923717870625011263 4565530105700633736 14206498045213108736 17132812998438203820 11927533836590761535 12317251816416165479 8230876511557432489 16553227763271924699 10684712391716102399 14638732785144863466 5612311962196159413 9429613911773157084 14041589177503229314 4026768258361602005 16875800308200061620 9585032411482762488 6318583314771111560 2867062949230395749 2792350244992372670 6212020118378096074 9614721115436400266 9143509741699098665 1721781812040905255 6725124306387932124 17200936819094848591 1410045388051291624 12137901546779105843 13249823237608017866 16930436939321279590 3081395867297089099 16674732737948550262 16337980630908115227 351612436481854165 14807818685661527943 1504570518089809917 11139699749603972152 5854222445520421392 13803776800104068321 4389886410922408441 15256685255380185392 13975087650832337232 2541696835217532293 2446933284792175419 14142214613303181698 13907695429814405624 597475306635648832 4451049065486609568 8844849550387170535 7861166667935129096 8950277198449936844 7711390579864894330 12872711876715679643 14264694519905234662 16059233214468816334 10016919510642268083 8911018906760951367 9782741322252404736 4251423870878024219 7571778296040968875 15314534602642746235 1493077013366053509 10963583907306968041 5261340916891709507 5684482026926519822 17515764301950530274 14941684515005204421 4415962417583474748 5768530851582949398 11454380907963918544 6145462408811677566 14496255468999098621 4896140112275006123 12889775854086161452 4118242288681081567 178208593725433390 4717266652401040562 6015181137511758517 17390856119628688068 4953939385659413980 6109470676902009116 12766386375808099368 6722163626481056731 4997024896586202682 8079952255907354829 18046016743209502770 9494276582226428424 4091753627127061107 16984215355701183285 12084477944610971827 17858942517556322105 16132573778430040410 13277820571743034642 2759476259063947330 1028971077209098861 3868039745064991352 14983972264688607879 5870635023604018398 6045797503822184089 14051546910329235380 2493698707041227260 16327453712078204954 11633170491999462420 244237527957133015 8021109837493417436 3713104012284070923 5524235862806503890 6111704277251637446 1309102543364558085 5729060364604168600 15015586184470675404 9363494391570708215 14266517011123572162 10889926868776903344 14200218542321045837 5094683596686271378 9194176648219355978 2110977040106561940 18099815621810305313 14404291975034064046 13426798354966029351 10416573666607035255 3712874582788466220 18395312828615136613 7027210959676314020 3810404753293673260 13181842115100040932 1818712947810449787 1738290362808096582 9261870409832815050 1270132822054974190 14757637740955907464 5982286622177384932 3039840849216442131 15410303138883784183 6271499166339602427 557763563769930933 10067397894824366435 4216157277774580307 16378088026009167777 10697729619811767545 4113844418201707339 6193905454895850436 7761191125186350237 1463220108466251634 14469673110173729462 11989002885969726564 18414193195746498076 12302284394393943949 4527288357012293187 15957391300468983755 13273916408028980429 18078785204866135743 15929285612623682557 3335039201548330484 16429111729628343090 14106272601995738727 5058986472136682551 15528962192187636734 7980929034063176057 8106780214100774667 8083304223330882363 18356120442174450479 7401543726034747919 12128777312328105866 1278664851834790907 10723741095284803870 10817301520440435973 10582814919834886890 16545595148828927672 18284140700963358594 15978858501212716481 3621732895419592013 7932532751071901155 6026160667260222874 8054711171157550324 7273061974965350195 9666097369819601076 12815474705892866854 1308073148595966741 5216763424117001116 1905602723182697641 12498471652567374921 18079221819429378589 12685007958575445686 4065176636050763014 1131484791237760923 5223827817075861002 773060519458226327 15227485715561632680 12021812831955574536 9708858339413525102 15287845978114151809 8973163391842195307 12780068428242003716 8982880751731175483 3662735656303168617 16799221355051542157 2739658577207601789 4137839125712309154 9785638363935174008 644132769425153460 3906235014131611073 13568757053131500000 11811788475605067668 14968096082967781189 2619218356837191614 2693359352165169488 2278855000510738797 11712587831576395365 3911821949156027396 16447410041468355612 15529510037453581655 10200750515292831070 15116658735585325260 10713711855685651559 1906660026833796554 12038352356394732627 3073029300555065339 7011106974291900531 235411152100395898 1099776338680472179 2197956258594363787 10726725197336577734 3150391897700897706 17664461137485715471 1121275837564668391 1751040317840372003 6646406225154056446 1406993819223376289 17735968428666563851 16761781680740892223 17510353394518365211 13121108932058154081 897485914703155913 10163704460191930181 7452188810088496305 1081664928168897263 13592999258362008197 8163369723642189099 7370549892482904761 6382038609131055414 5683789481542294675 2553458636233104854 7312998426320162906 4870315372307511238 9912904445873845666 2372244061216727832 8615507438981138823 4776118534506229230 3373379165057885169 9170901583049771872 12474841226345825916 15703137236163565095 2715709897457844114 12592640840620335237 13169001296150009140 12827403425220269849 11954114465234334349 9844970004753451549 2189896825426948869 2602346839299413453 9665420208735302168 13725330588875626594 12969535174097970087 6362965102588101976 15363004298107695191 10289064935942784553 15773730324549001322 4222079340445067845 7973728478501216940 2775164452347143357 11169657051789234748 14511962100128660028 285
next_genome_id: 10100
next_species_id: 32
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17]]
  splits: [[0, 6, 9], [1, 5, 10], [3, 5, 8], [4, 5, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0196101794739159, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575571785303202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07257617497592816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42517400013574225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07900592628338754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594232645776397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3635858010937879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6791599448935387, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1467274662764645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1925507972803545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0761968168302232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4576504390987222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3391252285907113, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15554969130969948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0761968168302232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29521931437411286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13545408059126007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32387080799557066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5058158676304925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7395431375528936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13545408059126007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7471915413553925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14458247109739386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0761968168302232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12092614984231531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8096953287243298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21482489100331703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0196101794739159, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6232594950442036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575571785303202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6617127193376324, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8177058008765468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2362019850391603, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.308399700196885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9585244669298973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10394059249354426, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29522001091952926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29521931437411286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4398972508408376, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.004785130299419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.184953224477294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597211348311424, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.2737508535034706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13477121033604544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7214015920216276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1963176999796974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6881659925972534, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4389131272368045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.359994602121303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8395469144389482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9585244669298973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2768549944319102, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.49235843036800564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6325962060850236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5531697997069847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1157575850173953, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6232594950442036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0780340576598646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597211348311424, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8177058008765468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2758368500558115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6881659925972534, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32682969709716353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7410477783334497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7053340759205955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1478451779244278, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.6069852246853533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8177058008765468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3440889574313029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4398972508408376, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6658844275231592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.184953224477294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597211348311424, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.49235843036800564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13477121033604544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4487641925591465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1883784019146268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6881659925972534, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2256178482228854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6118705304394187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.701547474994268, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.517244910455822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13545408059126007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.760000923973518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6206858066356623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8105335476855335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0326492589840677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2153311085189626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6876159107865965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38266511468598263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32682969709716353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6232594950442036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7410477783334497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7053340759205955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1478451779244278, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5048722581159957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4779603429005309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2622755858025534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4398972508408376, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0803537454963823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13545408059126007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07900592628338754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9807385434529138, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6658844275231592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.184953224477294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.115612387218084, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.42517400013574225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.035352842014411995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0108430594858813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5089258733592907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6881659925972534, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.632250408468501, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.49235843036800564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6325962060850236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0196101794739159, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14995231425378075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0761968168302232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42517400013574225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29521931437411286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4467475742452682, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5847770077453602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1391729221983611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0196101794739159, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.986228837633033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39039090274957955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575571785303202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.184953224477294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597211348311424, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.49235843036800564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07900592628338754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4487641925591465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152866291304744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416550217972014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7541856753912445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7057194783964416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.227048117178132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9321905888482653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0196101794739159, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575571785303202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42517400013574225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07900592628338754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03466109549678398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9691940931289875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6658844275231592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7410477783334497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7053340759205955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1478451779244278, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13477121033604544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3886776167327963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3364379768109744, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575571785303202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13545408059126007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8955764307815623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07900592628338754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1593130342069713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3304363829077865, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3247279845217448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.368885904578909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11354599526683512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11926210953630167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0196101794739159, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.070280623032822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13545408059126007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0761968168302232, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.0557646512141865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29521931437411286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9856359666566099, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4398972508408376, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.855078444173775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6877050432151584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.184953224477294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597211348311424, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.49235843036800564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29521931437411286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572172996848461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6611047616910195, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088431778463795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575571785303202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42517400013574225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07900592628338754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1232852299123963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384712019030585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.184953224477294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597211348311424, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.42517400013574225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13477121033604544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4487641925591465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1883784019146268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6881659925972534, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4627461462473996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905293736064646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9856990192847257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9585244669298973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8034314880463673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1867915029487965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.57218610009126, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.081527437528432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9725909282387997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550724378922925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8323542029868263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.664371700856726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564444824247151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7769295783287042, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766486141897712, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12726658810443398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8276619136952308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461679980329596, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5479758038920012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0708180172727815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1437374221277403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766486141897712, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.23323433913647484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3010406492780351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.081527437528432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5648237701999896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8945623707821325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13398746194753453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8323542029868263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3728200975425863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564444824247151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7769295783287042, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.115006134670668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076088624012874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1065224844574493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7678818440388363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.664371700856726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564444824247151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5015971404198629, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08189848360709207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5858946617174023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7353961563039612, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4194174111954405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10886706781885286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8853389027860754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461679980329596, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.397209851237433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43110619821689167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7259966719618807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.28197266528914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.009288293760564725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7927333045816624, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9725909282387997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550724378922925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8323542029868263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.422378499265746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7221288852528915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13150659306389711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.085885427682758, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43333609839686754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.496657201727037, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.894332104436868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3531416449472943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8323542029868263, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.7876872751792954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29422682574626086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7769295783287042, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0033205257696176105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601774525250377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.733696698400412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3472475746440016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.830600818649022, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5543944585473368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5055211153459034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8042492110840296, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9676436430921949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.766370949369527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6633507663685578, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.617430826547351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550724378922925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766486141897712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3577847715289628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.04075055827785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.213707066347271, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1367850861557505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6935950275759859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2585555205397996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23323433913647484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5460447409310527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3460156483217913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1109253031780653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4921487740237315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8716106339610438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6648287788205591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9176722266649807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5426492636713802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9623671796688059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3010406492780351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9948670001135844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.112684223822372, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.485950189349336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29422682574626086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461679980329596, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.645450897595273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1826467907758274, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4704825062461363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504660484287824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7062464800884156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0361164739104427, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454271983233354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3010406492780351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05901759910794413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32830108885731063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7296150985619807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550724378922925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3242208762435286, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564444824247151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.081527437528432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550724378922925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8323542029868263, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.2165927316881735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.664371700856726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564444824247151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.823987606950108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42394443066685894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4396253335158711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7353961563039612, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.4816099082037696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.333634166189639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11856982635050767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7769295783287042, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.308312595595674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9725909282387997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27083769807928226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42056239580253485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.664371700856726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564444824247151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7769295783287042, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.366220515376172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5535567453787451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.31969559490227, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10886706781885286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16484802867196696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.745988560892788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1404288276044685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6310469666009818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.010010406536083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -7.081527437528432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9767757306485563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766486141897712, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785508223347447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3010406492780351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.825980749310451, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12695315270693308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766486141897712, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7745346836763682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10886706781885286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445419001624324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461679980329596, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1198146360318626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.145568597979913, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10886706781885286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29422682574626086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461679980329596, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28121933732485693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21277935535404124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1331236167752925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4059624333656693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31232719327147246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29422682574626086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461679980329596, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -8, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7353961563039612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7678102202130928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3594590032829307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6425129837035836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.683363826515071, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.8437574303716779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7834551230348344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0753139949943573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.8437574303716779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24288910287191623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.747937543471196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7261901988702675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5301056727013832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9987801317762037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8067769308674122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07265148135565852, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6611511828015915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3491415619256233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.869568199754688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3427500577179136, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.8437574303716779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.336381703716676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2766276177807556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8743013209969954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.415655275963516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7834551230348344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8775614780159866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0934499535848834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7031940971841886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06417874184459285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31177270711283633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.106327188321786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14505115650273867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.50068739837958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6267385446424101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4198299542696589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.558297093705443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39105057932438614, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.106327188321786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.619819398970939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5583363036560338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.594230125052387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.943798145178204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07265148135565852, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.864213009646801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6581679054667218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8723607740515784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8973000519242212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.201535137305499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.868794669403387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.290721431562431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7834551230348344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7761240825970515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6826027720959562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.201535137305499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2143307886244965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.405321032203779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3989791326271632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.619819398970939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6171205050372696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07265148135565852, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6581679054667218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2266040597023857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8078398653168994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.201535137305499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06090810685588499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1714642825831099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7173850091691056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31177270711283633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.106327188321786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1120052609858318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.052622558946616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6267385446424101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9266540543148611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0638936303742703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17252574427295195, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8435541373186789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6657067026806385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13986898047860052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3389996517191876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0537453628237143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8298833892147313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7009941820756858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39105057932438614, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7834551230348344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.8437574303716779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27447421122927784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06626723503288906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.383365897250009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8743013209969954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6029171881617432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7774950870650936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0329401730258279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6826027720959562, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036799976266052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5755497401581741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.257147046963767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6227394983470232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8743013209969954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5307183046842063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8435541373186789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2756560876279085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7639983822706837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2918695860123439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7592489807173004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9982762133305924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0729102065213127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39105057932438614, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.991550861010093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9357611639296013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8743013209969954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.415655275963516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6167560765267275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3501229960038945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9146798622304799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2612702391306159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3515865815652162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7638636320363246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6295029710625228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31269495343689013, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 2.415655275963516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.619819398970939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5831011460645907, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5583363036560338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06387294908804328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31603628596217015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.106327188321786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.619819398970939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.052622558946616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5066534354213169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5241121984599639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07265148135565852, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6826027720959562, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6897450308448649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1708907716709772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9801530889392001, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.864213009646801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31177270711283633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9796587789913842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.664352888671134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.767614278279651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8776810310976877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7834551230348344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33399817250907177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18705893489654524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6826027720959562, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.4947584455393511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7836784923504314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31177270711283633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.106327188321786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9918552900544446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.664352888671134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9266540543148611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0638936303742703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19402054603326374, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8435541373186789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31177270711283633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2756560876279085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5804344259741396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7224707229906593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7800598320980492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026635322101103198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0638936303742703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44429134729574243, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5165691188379675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.4266930195245016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.838970116111917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
species:
  - id: 0
    best_fitness: 22.05690806585505
    last_improved: 93
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10052, 10069, 10070, 10071, 10072, 10073, 10082, 10086, 10090, 10093, 10094, 10096, 10099]
    representative:
      id: 9921
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8348902219145644, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.0648288037206717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.7410477783334497, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8378304783084707, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6398090579143562, enabled: false}
        - {innovation: 5, source: 0, target: 6, weight: 0.49270407544511274, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.13477121033604544, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.08549247826262757, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5275883370269108, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.307046686055181, enabled: true}
  - id: 29
    best_fitness: 9.9962803368268
    last_improved: 99
    created: 96
    members: [10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068]
    representative:
      id: 9945
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -7.776627420736959, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8400243648101178, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1188938323096185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4746548434756026, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8323542029868263, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.14312366080420375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5640049004257919, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.8557901255163705, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.0864792605445506, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8126860574185508, enabled: true}
  - id: 30
    best_fitness: 22.05690806585505
    last_improved: 98
    created: 97
    members: [10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10083, 10084, 10085, 10087, 10088, 10089, 10091, 10092, 10095, 10097, 10098]
    representative:
      id: 9969
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.19081900151675257, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3176765074110325, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.082562532341311, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.38789226084522954, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8743013209969954, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4657424759136708, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5583363036560338, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1684300306225914, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0638936303742703, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.36368556563510984, enabled: true}
champion:
  fitness: 22.05690806585505
  generation: 93
  genome:
    id: 9383
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.8437574303716779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
history:
  - [0, 1.6298138154094244, 0.041401489772809115, 0.2308810857502745, 0, 51, 1, 6, 10, 0]
  - [1, 2.797430334595007, 0.11225855711200439, 0.43659872295683877, 0, 186, 1, 6, 10, 0]
  - [2, 5.349773036017703, 0.233712086548304, 0.7482612462750817, 0, 273, 1, 6, 10, 0]
  - [3, 9.541889227750385, 0.8749325386202923, 1.846109968396021, 0, 360, 1, 6, 10, 0]
  - [4, 10.21221576736024, 1.2940426802352982, 1.9853946983883248, 0, 420, 1, 6, 10, 0]
  - [5, 11.099702082562795, 1.380803204035609, 1.92331482947866, 0, 594, 1, 6, 10, 0]
  - [6, 12.800150612297424, 1.7687557482814285, 2.3465044647688043, 0, 645, 1, 6, 10, 0]
  - [7, 12.800150612297424, 1.8550042356895144, 2.586043411049409, 0, 700, 1, 6, 10, 0]
  - [8, 12.800150612297424, 1.8635993694569473, 2.3769881984695416, 0, 800, 1, 6, 10, 0]
  - [9, 12.800150612297424, 2.099554400129624, 2.4729631991941052, 0, 900, 1, 6, 10, 0]
  - [10, 13.188719542646544, 1.981209403419187, 2.615300470825792, 0, 1077, 1, 6, 10, 0]
  - [11, 13.188719542646544, 2.458850096930377, 2.705229358180428, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 13.188719542646544, 1.8790747776443788, 2.379439398816552, 0, 1200, 1, 6, 10.07, 0.08]
  - [13, 13.901501954604942, 2.4346600070193163, 2.960843980479149, 0, 1311, 1, 6, 10.06, 0.09]
  - [14, 13.901501954604942, 1.8109921812085858, 2.6888348829651543, 0, 1400, 2, 6, 9.93, 0]
  - [15, 13.901501954604942, 1.678142560516149, 2.459599513309142, 0, 1500, 1, 6, 9.67, 0.01]
  - [16, 13.901501954604942, 1.841480333416458, 2.4450805556096102, 0, 1600, 1, 6, 9.63, 0]
  - [17, 13.901501954604942, 1.7351780855670862, 2.662876574408385, 0, 1700, 1, 6, 9.41, 0]
  - [18, 13.901501954604942, 1.852841929307264, 2.574501442110872, 0, 1800, 1, 6, 9.43, 0]
  - [19, 13.901501954604942, 1.8516812564260972, 2.4737881477408075, 0, 1900, 2, 6, 9.53, 0.01]
  - [20, 13.901501954604942, 2.0453850164433827, 2.7355945278216933, 0, 2000, 3, 6, 9.38, 0]
  - [21, 13.901501954604942, 1.9795551488117844, 2.761748692465315, 0, 2100, 2, 6, 9.46, 0]
  - [22, 13.901501954604942, 2.1396719616863735, 2.827756900650627, 0, 2200, 3, 6, 9.49, 0]
  - [23, 13.901501954604942, 2.030537397565869, 2.6349696449989537, 0, 2300, 1, 6, 9.27, 0]
  - [24, 13.901501954604942, 2.1526345843298405, 2.9266662382264657, 0, 2400, 1, 6, 9.36, 0]
  - [25, 13.901501954604942, 2.566456511569852, 3.1739077382843712, 0, 2500, 2, 6, 9.44, 0]
  - [26, 13.901501954604942, 2.50061027890493, 2.912837323727332, 0, 2600, 2, 6, 9.18, 0]
  - [27, 13.901501954604942, 2.0778530493992844, 2.638045448064809, 0, 2700, 2, 6, 9.11, 0]
  - [28, 13.901501954604942, 1.883755716348963, 2.5482500182794716, 0, 2800, 3, 6, 9.15, 0]
  - [29, 14.454904158800687, 2.3793841559476503, 3.08699211232134, 0, 2981, 2, 6, 9.15, 0]
  - [30, 14.454904158800687, 2.115536653509601, 2.6626755271725253, 0, 3000, 3, 6, 9.43, 0]
  - [31, 14.454904158800687, 2.058753643064974, 2.805687989520734, 0, 3153, 2, 6, 9.37, 0]
  - [32, 14.454904158800687, 2.4785223397986296, 3.1707230151723937, 0, 3200, 4, 6, 9.43, 0.01]
  - [33, 14.454904158800687, 2.6052743062776424, 3.2447917530905896, 0, 3300, 2, 6, 9.7, 0]
  - [34, 14.454904158800687, 2.463981324551087, 3.0061995672087756, 0, 3400, 3, 6, 9.69, 0]
  - [35, 14.454904158800687, 2.195048897575995, 2.6935768748012374, 0, 3500, 2, 6, 9.62, 0]
  - [36, 14.454904158800687, 2.592130218229028, 3.128789973050445, 0, 3600, 3, 6, 9.41, 0]
  - [37, 14.454904158800687, 2.9851088883284094, 3.4879354370039692, 0, 3700, 2, 6, 9.81, 0]
  - [38, 14.454904158800687, 3.586040650809337, 3.339624454241657, 0, 3800, 3, 6, 9.82, 0]
  - [39, 14.454904158800687, 2.7725892956685203, 2.990456842058114, 0, 3900, 3, 6, 9.91, 0]
  - [40, 14.454904158800687, 2.6032937353023713, 2.9136438429990377, 0, 4000, 2, 6, 9.95, 0]
  - [41, 15.807445403823227, 3.942938806372678, 4.533168469251054, 0, 4132, 2, 6, 9.15, 0]
  - [42, 15.807445403823227, 2.9740778994766033, 3.860380520531466, 0, 4245, 3, 6, 9.36, 0]
  - [43, 15.807445403823227, 2.118932179698454, 3.190417618932663, 0, 4300, 2, 6, 9.17, 0]
  - [44, 15.807445403823227, 2.3553993675214904, 2.9769244161014274, 0, 4400, 2, 6, 9.64, 0]
  - [45, 15.807445403823227, 2.1376959669999236, 2.936701506076782, 0, 4500, 3, 6, 9.85, 0]
  - [46, 15.86253143847066, 3.8944004995906543, 5.025637715194415, 0, 4693, 2, 6, 9.14, 0]
  - [47, 16.774371616155474, 3.7493310720899204, 4.628454437194684, 0, 4750, 2, 6, 9.42, 0]
  - [48, 16.774371616155474, 3.247342739693517, 3.7599422522774573, 0, 4800, 1, 6, 9.33, 0]
  - [49, 16.811394800172373, 2.9684568919015732, 3.9671528778372434, 0, 4961, 1, 6, 9.23, 0]
  - [50, 16.811394800172373, 2.5230054375295867, 3.661439186349697, 0, 5000, 1, 6, 9.23, 0.01]
  - [51, 16.811394800172373, 2.375618298899883, 3.640953637322775, 0, 5100, 1, 6, 9.24, 0.04]
  - [52, 16.811394800172373, 2.587475382591287, 3.8543690314231713, 0, 5200, 1, 6, 9.26, 0]
  - [53, 16.811394800172373, 2.98225290450174, 3.7310254516449244, 0, 5300, 1, 6, 9.19, 0]
  - [54, 16.811394800172373, 2.4526636408819282, 3.386902524990098, 0, 5400, 1, 6, 9.17, 0]
  - [55, 16.811394800172373, 2.7091108286407417, 3.696887036966095, 0, 5500, 1, 6, 9.31, 0]
  - [56, 16.811394800172373, 2.5133913625752937, 3.3583274085921637, 0, 5600, 1, 6, 9.22, 0]
  - [57, 16.811394800172373, 2.0215247888631587, 2.8678759043458606, 0, 5700, 1, 6, 9.32, 0]
  - [58, 20.18141787462223, 2.329643600816199, 3.5399374212572097, 0, 5808, 1, 6, 9.25, 0]
  - [59, 20.18141787462223, 2.509259972019842, 3.615825906041552, 0, 5900, 2, 6, 9.27, 0]
  - [60, 20.18141787462223, 2.4495635820213626, 3.524216545538454, 0, 6000, 2, 6, 9.11, 0]
  - [61, 20.18141787462223, 1.9802584327990247, 3.235858079607839, 0, 6100, 2, 6, 9.3, 0]
  - [62, 20.18141787462223, 2.4731946455713394, 3.0813368505590715, 0, 6200, 1, 6, 9.21, 0]
  - [63, 20.18141787462223, 2.3676735075521536, 3.4500076109815616, 0, 6300, 3, 6, 9.28, 0]
  - [64, 20.18141787462223, 3.146725679172196, 3.907198385654538, 0, 6400, 3, 6, 9.33, 0]
  - [65, 20.18141787462223, 2.7371069596769457, 3.4856208941637754, 0, 6500, 2, 6, 9.28, 0]
  - [66, 20.18141787462223, 2.469105465919955, 3.6179448478607674, 0, 6600, 3, 6, 9.62, 0]
  - [67, 20.18141787462223, 2.305152137424155, 3.493626996711251, 0, 6700, 2, 6, 9.71, 0]
  - [68, 20.18141787462223, 2.234859787078006, 3.3946296454302467, 0, 6800, 3, 6, 9.79, 0]
  - [69, 20.188363076014404, 2.51272782852144, 3.7098832182369614, 0, 6922, 3, 6, 9.59, 0]
  - [70, 20.188363076014404, 2.634643656878809, 4.347693503986289, 0, 7000, 2, 6, 9.46, 0]
  - [71, 20.188363076014404, 2.2336694682022147, 3.6905535406167114, 0, 7100, 2, 6, 9.23, 0]
  - [72, 20.188363076014404, 2.493549630913448, 3.6813404706607358, 0, 7200, 2, 6, 9.19, 0]
  - [73, 20.188363076014404, 2.1227893051867444, 3.1846729880620233, 0, 7300, 2, 6, 9.35, 0]
  - [74, 20.188363076014404, 2.8085527845214586, 3.40878434700175, 0, 7400, 2, 6, 9.84, 0]
  - [75, 20.188363076014404, 2.6555218683041684, 3.592736172822056, 0, 7500, 2, 6, 9.7, 0]
  - [76, 20.188363076014404, 3.183553798224329, 4.246845505244504, 0, 7600, 2, 6, 9.19, 0]
  - [77, 20.188363076014404, 2.9395332483360357, 4.247237929160901, 0, 7700, 2, 6, 9.37, 0]
  - [78, 20.188363076014404, 2.5012348495201637, 3.62113966963746, 0, 7800, 3, 6, 9.3, 0]
  - [79, 20.188363076014404, 3.1427159215371243, 3.9127947181932523, 0, 7900, 3, 6, 9.32, 0]
  - [80, 20.188363076014404, 2.3761217171433633, 3.3726982193502812, 0, 8000, 2, 6, 9.34, 0]
  - [81, 20.188363076014404, 2.6405164170839908, 3.848990195953395, 0, 8100, 2, 6, 9.29, 0]
  - [82, 20.188363076014404, 2.3091063312327735, 3.4224469133244164, 0, 8246, 1, 6, 9.25, 0]
  - [83, 20.188363076014404, 2.846782825304718, 4.023118633358287, 0, 8300, 3, 6, 9.28, 0]
  - [84, 20.188363076014404, 3.0720921058946122, 3.961291637922296, 0, 8400, 2, 6, 9.08, 0.01]
  - [85, 20.188363076014404, 3.2701221739098947, 4.084039352509554, 0, 8500, 2, 6, 9.24, 0]
  - [86, 20.188363076014404, 2.8011900574035224, 4.1649077632619775, 0, 8600, 2, 6, 9.26, 0.01]
  - [87, 21.875587116635312, 3.5567888366647096, 4.437431692157965, 0, 8712, 2, 6, 9.32, 0]
  - [88, 21.875587116635312, 3.5496842742098256, 4.237208510097253, 0, 8800, 2, 6, 9.27, 0]
  - [89, 21.875587116635312, 2.9073196592348745, 3.942514646531879, 0, 8900, 2, 6, 9.29, 0]
  - [90, 21.875587116635312, 2.2257695175616568, 3.476446936441011, 0, 9000, 2, 6, 9.28, 0]
  - [91, 21.875587116635312, 2.2672840608233504, 3.322410368890038, 0, 9135, 2, 6, 9.38, 0]
  - [92, 21.875587116635312, 2.2855605610578977, 3.2736564599572615, 0, 9237, 2, 6, 9.42, 0]
  - [93, 22.05690806585505, 2.011586753813016, 3.5461562389821464, 0, 9383, 3, 6, 9.33, 0]
  - [94, 22.05690806585505, 1.9777872407457258, 3.0263561346474113, 0, 9400, 2, 6, 9.58, 0]
  - [95, 22.05690806585505, 2.3455701566112253, 3.3022957889115543, 0, 9533, 3, 6, 9.58, 0]
  - [96, 22.05690806585505, 2.121055919639843, 3.1411244737939796, 0, 9600, 3, 6, 9.36, 0]
  - [97, 22.05690806585505, 3.1163733407715695, 3.4150046981959563, 0, 9700, 4, 6, 9.25, 0]
  - [98, 22.05690806585505, 2.873407929945177, 3.9412759316614605, 0, 9800, 4, 6, 9.67, 0]
  - [99, 22.05690806585505, 2.9363233000210247, 3.782754037441236, 0, 9948, 3, 6, 9.56, 0]
# checksum 51a04d53c7726948
