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

rng: 4003019607157833033 11939028804352212323 7241721273092765435 14729103274246582379 13034420483683708362 3262927878655647895 321683554496786789 10538319690420809662 3565518588665536801 12999372960361952726 8473891899541955188 12269975343617091800 1269221014656625953 17077629952024048063 3233773063488796061 6070797192401506155 8801132569469064958 3688334470837011797 333408656653496536 2310742558945040844 4321638560873330981 5127572989191637921 14753924920765425924 10933582627349338927 12859577693806649312 14892190579719235338 10614039578935706683 3438994082469903822 13130006585244427691 6406726498216893328 229897137801272159 8511839550965949607 5738359293268617615 5792676641494962467 3822813739098466645 16428472354723603290 11437990915794094871 5220102469785631949 4609704802778555154 15094797336763561102 68618450057849938 15625710581731612006 967575443760340084 5126385538755319636 14904028295572930634 10340869409983943326 16538490927251344354 12765676514787674819 17920602980297638695 9704264940603510881 17262139288390919801 15766821077408930645 17657578854525851686 15723602812999044982 9238392194705834701 5498347826999340948 3926877431163797248 18437397004783632358 2426581215207604833 18366696361110739834 9338994931282606886 4520791999949326298 17661918917743048146 17854349566902983366 375476917986067017 146768507268122702 14831520365641909491 11723066102960002252 10447520500126596649 12764196126021650996 10794545673753058472 10864574291967152483 17535164569880341439 15615697662419360970 13744232093307688896 2171485010288790831 18387037467738681618 4212659156422451937 17661661553259437923 10157678115341805945 6949829468447411807 6499767031235115152 13379876359102278129 2700450939158880236 2480635241948466689 11611909142492893928 9271620194847747461 1724282294485026777 4598879536276032429 11082712103881002586 7017525109253976303 10009189591306104063 15495282175345694451 13199920177524458082 6254491546677982074 12530440822102489591 10508578358617329645 13878064264547420219 13625633832162861854 233205263712295479 18371401862305368063 7498423606927054283 7945223794618847823 14285997862726994283 5823236259143158005 9413069096932744590 18333651790420517409 14470292999983556050 5901316771845845035 14038656671652108674 11342620859050634605 16671629299957066608 13988029801488413449 363726808848815733 16096412045822805986 1414767262154331483 16713558645316847783 13946857547819170238 2536937354119318259 7380854308790131003 14894994201153478142 11845739222543767560 12682830822804848284 1269503050875303546 6887664250742877550 1500025354023509531 1650201788775843798 16311306066182749575 4682914382465387009 2570451261772127095 1267276398555052748 14787915026057650162 3303674136782968326 2213230047053139214 16368253468931944602 986925758169159870 17535428098169745694 11120588304993292426 5145567535313595475 11280084881467564275 16056314337711250221 7051944005751041605 12802561926983462225 219638845477343004 3303000842836048305 5095413099173688511 4210109727989206481 9863546335572023888 1481100050152811547 6694403419637385155 16482260166880157604 9123590698730795188 14073833523170548158 601404092884746318 6083455114933342894 17799005586535575694 10493996692845473869 4946315664952784199 11444183204020367925 2701842799250367507 16005878502510990582 9389014241338003185 17545313068985436089 14899529490696557697 595815903515390234 18435606288089602226 2301041033111653985 3740715885371466311 6208626630822349731 6637002153793813269 14317697218690024516 746760744459465349 17567378110169249557 3236303158504726935 8810080128660594005 938876036186629079 8286751538086287937 2905952946899000657 10089650440054838357 596357752811096097 15297150786863697142 517851267796731637 6538418690967338853 16283180227741730671 16746361032392508053 760410657374190143 2310721281423500399 8521059411140879691 6986553801415048488 1470926284968413470 4840519126816140390 7426739707693486768 14398909076762241798 12741102524236899479 2434943898114503279 6891696350970451822 13771034550918918785 8955302698672177489 2945607149451929808 14138028207645710845 2592678311509234150 6487133938086335684 2497542911725121832 6674919185928763639 17405092684639648237 3444504744015499677 1895338787031204217 7753278065225332551 18230431401050105152 13929590560118021134 12488295335365068703 6825035789568320016 6454874598210911303 3963816455217252072 1764967479936687263 5555760444031175555 10154405901437494227 15092503712728793573 627848815369833161 16257525556020268625 2557103963818286575 11845778460102856999 4596971786014332792 15003980994820140396 16548928709491472404 15557039280931667580 5177637712269585491 12905251797813210657 3290067924158276922 14545041074367238125 436969300506783369 12561223096874432163 10330011003115478152 7986183504055623236 11518442586872441596 92121548248779555 8452623900566716107 14270619267734648904 8196845668383122070 15616448742150247276 5833880945036969208 332292263257362508 3386910456289743569 18052550670511722990 7431121957982835805 9978524244732560242 10084084121631090951 5936676144046500197 6223066880870415795 1337563271051892313 13425440576103839442 14213182306853200786 2798289153158771358 12166835249044487539 9845957971171193153 3732400398504455229 8706354749439902965 13784801950048288819 2577874201825949851 9410549393775791442 3197990457357191473 9862241547941937887 17320596204100225067 7971385067763232152 14306929119565417181 4003656551615022401 16732058085340132501 650936581171735513 10414961819930544187 12060351960531251509 16499217321418218794 12781509432774367762 5931563655703495433 9397110503309469988 8042529952008792812 13174392733644602740 13735904314383731830 2782085441233850513 16179880478493371939 15291825861985432069 9923610931038996006 6321598304265780371 1750464151558374032 6275081631083903397 2759939438243440152 14303037534993851571 8693192940821472426 6591718813332363741 17266757520959898972 8561612551832691111 15025013623356969360 1246955955321055540 6801727109424443133 8384856357413276831 4970867574651906992 15803822343300138990 6971457533329230517 16887262514795886096 1972804314323927621 1268005849372299164 2006014427269110982 14100769092943978756 6729453225057631384 6801965385682598358 11631435311724232823 20002028843705945 1589451981798512934 3048954171332106380 15848663221687530086 16059649899647068239 3906284732122373798 7515103147363866563 64
next_genome_id: 10100
next_species_id: 24
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[1, 6, 10], [2, 6, 9], [3, 6, 7], [4, 5, 8], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.703822774215211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4829554132983571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084976271198994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1606687677556446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3854962008329186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.25989087704264, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5644283886590691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5344267612533087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7055220994450908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9654470536287323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007246982934359103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.673745121661885, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35636207722094027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7306574913577211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.2128242851026725, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33844736781076407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4971768813646129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7260260870543043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.117350808761228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.342299899107437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49277486451499497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9024035971933927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.719454025528158, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1765029667184232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7543222587461962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06713228519547171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6188943498484782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2414163298487693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4265177458497273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30346030481047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.273232226580825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47795458351153847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6835399970675519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9066833205671141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.299001156206754, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8662136704276313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5405750930454656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3207751575115827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.434800654975513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3493526790943395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.435374051667238, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7686970715424617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8984723564397161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8212481319393351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.46412673577537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.572574973472102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.885015393643844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.447235614104895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.124146190308731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2310566811417387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3493135446358284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4826452136102977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49277486451499497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0067036127196733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9707538611702393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7633832000600016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4977759635300505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7060213510127094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.308032899961761, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685710144053795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0833310467527344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7123151528065863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3083862664351502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9198572177794879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4538103353658722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685710144053795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.63167809668582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.686546142050549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.65213108812314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007246982934359103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6853880014270746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1765029667184232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.880609036851121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11035077713031549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.823990730968511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.206149130545835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7531981122434217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6090839887950967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7237662498115891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.692498081767204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6149335442867045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26059468739843183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.116508338959583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4255417171223947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49277486451499497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9024035971933927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.922680273267258, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019942732602913793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0570024931067628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.178907247298168, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3778737019258056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.59430907698487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15902214546786012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.400821638914576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9066833205671141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04627135112224773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06473792888064045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7026257404397596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15902214546786012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.400821638914576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9188714653616278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5801572357414746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04316044671169303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6112412519265176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4159228120345071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.343944734265883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.51771467692351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4928980875228919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.87038419060869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7570264624012384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241291894255782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08669472036594117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685710144053795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.223184810704108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1031423084323357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5318811245582629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5029119528044803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46313667063960545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032193450559218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424110278498102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4971768813646129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.500048277126938, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.59116862932509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20645063364725225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424110278498102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3520666521266369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2234080821156872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3493526790943395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.107280532071738, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3207751575115827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.314772808640245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.206149130545835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21753402704820007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4971768813646129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8829769454679678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.307508276446665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6186565228039176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0968177412020097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.411677774363428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6091425386053486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36834305740423257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.400821638914576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3683901191464365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4084772866943154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.49039052665507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.823990730968511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2113350930056044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.01732149835301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5246164955748873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1873965785033841, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0950192324628962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.653868520815713, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.414377908246459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1765858416994677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6376894767268803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5286020755694922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16134384861328965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34143594176544856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.178907247298168, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.212410191656316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3207751575115827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0468312212538518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9916546584076251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7664208652495907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6459227667779199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.4049420449192755, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20001959889387794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30479783048483355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24303976663260668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7412236937333683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.058846679616987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.459074942527624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4928980875228919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8687046261422582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5644283886590691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.689688235629877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.325189060820965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3701912778270655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9568595489058707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.295193282560771, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0968177412020097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8338787082690924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7707076486979112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.400821638914576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7452443302390173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.764302490577113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3508329338065123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0272752001440235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4928980875228919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5536549194679459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.168859091092225, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.199303701829424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2807552505911728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250458826141386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6922844451218224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1827312960840732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768907853654372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0067036127196733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7385200012057553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1416172486411631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.255876814166495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0140988436446947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.659699770941652, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7920159819044729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.924927251491325, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.350293867780511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4766956698367029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.650326297549021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16770886103369753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3701912778270655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7604560251653154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.592602072429937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.068313917028924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.88317256795344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01918705926557407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3701912778270655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1331498671289606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3716168766800685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.16730225365948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1404889107735452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7338139686166691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.500048277126938, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5838615453936176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2115935513410223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4971768813646129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27577958522877843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05143967791505388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361569149100466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9625480763248335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18608110850734005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9021021335012446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0067036127196733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31386890023593206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.600877952298408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.500749748514832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.36699232882983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3701912778270655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007246982934359103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.806867303326346, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10589551732592883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3964831532327273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.289883574484147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2848411807171547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3769656444972287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6182440400925571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.359015701014059, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.735975725741072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685710144053795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0385580766437976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5558813284620827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30366888890580757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42266029059513205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39326845389905907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2253318553783235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7664208652495907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04604165669778679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21081649426477211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.141385286543542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.811725048779321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23524201691135777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521567443319809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.413268721438149, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2310566811417387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33896666698210537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.116508338959583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1069760801546025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42735285874621953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3701912778270655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9024035971933927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032193450559218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4581863044914414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7190040741095131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8330267540182058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8302614334709664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7213441046779496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38616168005586016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09809857407708528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6071082367771873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.221249209597488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9232314163852497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.018600357430002656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34712309088784055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.178907247298168, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1413258833691976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2778544619450205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.10036240726902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.418881553036762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619978881166936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.012963287666185597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22564339602698416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9481191697693988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032193450559218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.9931311403353575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23362675963536267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.848889458367679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1608188442548255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.444824307947546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0560319455544702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.047883418474565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.199303701829424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9883676017789909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2013257974484139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04029519887403943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.924927251491325, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8460478084404017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8368092871448782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347885298040819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9883676017789909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.98891720230153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5256064401032604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22564339602698416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.924216869691095, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5796409169828303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7629781289638395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.178907247298168, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2130457591190846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032193450559218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424110278498102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3493526790943395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0854625271744531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21506721628149128, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.779221875288668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45394193748931877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24173870001007702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37900787580321416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6011919837898333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6743675507281566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.256565814003606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30495762203268495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9833218848035694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.295193282560771, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01573569275987513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393005148425904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.390352239667967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23362675963536267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.638812195987756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.546404978530532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5615724764585677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3846090790589596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.3534132162011305, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4482776951148457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4140227656663185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3013736395883937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6625014908579301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44873622063262686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1933997359828175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3626428154269763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.414377908246459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7471524677276127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7664208652495907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.178907247298168, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5463627989794024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.097486300027022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6889583966532054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.646637423460328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5213033018585354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.448729472629563, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7343693973770256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0460748231399197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25530217426834323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32641093763441587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5176672041482534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14722293646265427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5209851321438415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9072040796899223, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6329759196652844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1324716921898097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.823990730968511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.841987048772826, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.127176834091938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4971768813646129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9689469047871462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.500048277126938, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685710144053795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5846910828682854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1031423084323357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1977825942399183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2115935513410223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47165761159026104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9781106693956153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.223038931873937, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10622082531262486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0461911234278527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6821101416995177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17179932434027206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4928980875228919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0067036127196733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8383185449926351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36425816396392496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0468312212538518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.336628687014894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0021731448055796743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7664208652495907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04604165669778679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.114946813037205, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032193450559218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4192004394268247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424110278498102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17289924938093026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6918745731145126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9977286276023154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4704228398961842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9224985652973061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427183582787805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.583546262986861, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.582787797290197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3207751575115827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.781098966663963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768907853654372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.280791274476284, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3207751575115827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8543948108866022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.325189060820965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07318613026817022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.295193282560771, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4869498513207795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3458411035292901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3321908034731287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4692781801934025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15902214546786012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.527627037402245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.357086189881426, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.206149130545835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23512642592848176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1313324639948399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3769656444972287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.199303701829424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2807552505911728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11918287645645279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.924927251491325, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0468312212538518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.414377908246459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.823990730968511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.46412673577537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9663031569323122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8983565635315487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4692781801934025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8969697716020528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2115935513410223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8327333581465721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.895851965706458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13958946862335747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.823990730968511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 24
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9996
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.37115641872484717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9741247930356491, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7290122428973325, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5265238037942699, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.16063718535391858, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5808454667158267, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5052186741086806, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
champion:
  fitness: 10
  generation: 24
  genome:
    id: 2432
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425926834063384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0859543312101287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1264058104196497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7612261543638472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45824250299499764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8066181085098523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1513909699824536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49284960038827785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.178888812015898, enabled: true}
history:
  - [0, 0.028471848773249226, 0.00028471849240634, 0.002832913183588508, 0, 8, 1, 6, 10, 0]
  - [1, 8.39102394323905, 0.08419495792012394, 0.8348725313978546, 0, 158, 1, 6, 10, 0]
  - [2, 8.39102394323905, 0.11119950717203084, 0.8752410456785837, 0, 200, 1, 6, 10, 0]
  - [3, 8.39102394323905, 0.09066322792173706, 0.8357322762319753, 0, 300, 1, 6, 10, 0]
  - [4, 8.39102394323905, 0.0839112901376151, 0.8348962352618626, 0, 400, 1, 6, 10, 0]
  - [5, 8.39102394323905, 0.09582450631137476, 0.8405366403593811, 0, 500, 1, 6, 10, 0]
  - [6, 8.39102394323905, 0.09230703435947736, 0.8381966611509171, 0, 600, 1, 6, 10, 0]
  - [7, 8.39102394323905, 0.12234353140465021, 0.8682934977423823, 0, 700, 1, 6, 10, 0]
  - [8, 8.39102394323905, 0.2259651338390288, 1.2044695623675115, 0, 800, 1, 6, 10, 0]
  - [9, 9.015105068201379, 0.2955992079618956, 1.3576360259306408, 0, 966, 1, 6, 10.01, 0.01]
  - [10, 9.015105068201379, 0.12826922922295256, 0.9661517920059466, 0, 1000, 2, 6, 10, 0]
  - [11, 9.015105068201379, 0.219515960444777, 1.162785934969361, 0, 1100, 1, 6, 10, 0]
  - [12, 9.015105068201379, 0.19277609795894105, 1.0917354474815903, 0, 1200, 1, 6, 10, 0]
  - [13, 9.015105068201379, 0.1980164798648962, 1.1159056812299932, 0, 1300, 1, 6, 10, 0]
  - [14, 9.015105068201379, 0.2544702545896722, 1.2076631841121594, 0, 1400, 1, 6, 10, 0]
  - [15, 9.015105068201379, 0.18118505778485225, 1.0161015622150416, 0, 1500, 1, 6, 10, 0]
  - [16, 9.015105068201379, 0.20636166808762518, 1.0073213544188016, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.015105068201379, 0.33044018338500486, 1.194206962578189, 0, 1700, 1, 6, 10, 0]
  - [18, 9.015105068201379, 0.44966242060595596, 1.2881410847863974, 0, 1800, 2, 6, 10, 0]
  - [19, 9.015105068201379, 0.4038076839793822, 1.4553283954428728, 0, 1900, 1, 6, 10, 0]
  - [20, 9.015105068201379, 0.4668837437219227, 1.5119761916111747, 0, 2000, 2, 6, 10, 0]
  - [21, 9.015105068201379, 0.6278394547427626, 1.6410437916802412, 0, 2100, 1, 6, 10, 0]
  - [22, 9.015105068201379, 0.606035120931704, 1.7026464565154793, 0, 2200, 2, 6, 10, 0]
  - [23, 9.015105068201379, 0.8911480408531973, 1.8961832639995928, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.0297861784063265, 2.256727687455944, 0, 2432, 2, 6, 10, 0]
  - [25, 10, 1.075677723164533, 2.3072257992049963, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 1.6049901434154747, 2.565021085298388, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 1.2327349728625676, 2.162297803024729, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 1.6428242523006247, 2.4772817359017587, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 1.4903071915170265, 2.40067175601024, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.6388013463680338, 2.7168487179657888, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.0049191104858044, 2.021591777465661, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 1.6149170834401263, 2.390897602009318, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.4012552187931009, 2.4738850126614365, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.119547436915211, 2.8230851123510794, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 1.7044070468407697, 2.7351588847335013, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 1.6598081560417168, 2.7757047843501965, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 1.4949960710307868, 2.522394250930474, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 1.3600293640951042, 2.2423406808235993, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 1.6136474168010069, 2.38080235329471, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.3682046775437038, 2.550096269210072, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 2.3872381394205617, 3.0393981822585707, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.7043202005089455, 2.868046913455585, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 1.9276868869676347, 2.7600355014560303, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.6453423832715282, 2.7988215907448697, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.198690054823601, 3.1111909048141793, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.3351287229979625, 2.976623439309954, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.9477353422926824, 2.8318191237154107, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.105336050891375, 3.070372236082108, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.6996420794161802, 2.537896716644537, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 1.7910157999682812, 2.8917618947806654, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.7602882541009361, 2.6081830113544604, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.9970202972826012, 2.7947643987974744, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 2.010259819512691, 2.665288106240416, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.038078964257749, 2.8639795954133165, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 1.8262615461622227, 2.660223451718179, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 1.6259983222028622, 2.437846595880151, 0, 5600, 1, 6, 10.01, 0.01]
  - [57, 10, 2.0437413141175846, 2.686542907420916, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 2.259501046442416, 2.92863413588267, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.252982006930485, 3.000348863079239, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 2.5254087514602097, 3.239497026039127, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.6668567853495575, 3.206627490316425, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 2.1477911556705385, 2.96242360541886, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 2.0978497039596022, 2.9388497222833623, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 2.4991978942215978, 3.03763258895575, 0, 6400, 3, 6, 10, 0]
  - [65, 10, 2.900061827141128, 3.1598416490829564, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 3.000726505478539, 3.114246268950805, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 3.095918383810109, 3.2570277801767387, 0, 6700, 1, 6, 10.01, 0.01]
  - [68, 10, 2.079259881985859, 2.9126249948404634, 0, 6800, 1, 6, 10.04, 0.05]
  - [69, 10, 2.105720635236133, 3.131624707130943, 0, 6900, 1, 6, 9.95, 0.01]
  - [70, 10, 2.103752272052535, 2.9373722213183036, 0, 7000, 1, 6, 9.96, 0.05]
  - [71, 10, 2.8269075287375545, 3.250760752291863, 0, 7100, 1, 6, 9.83, 0.02]
  - [72, 10, 1.7366540212247625, 2.630681229426779, 0, 7200, 1, 6, 9.68, 0]
  - [73, 10, 2.1612643639971414, 2.954492789832502, 0, 7300, 1, 6, 9.57, 0]
  - [74, 10, 2.7003299349950756, 3.1551075828938786, 0, 7400, 2, 6, 9.62, 0]
  - [75, 10, 2.1119157462104625, 3.0602442422532943, 0, 7500, 2, 6, 9.8, 0]
  - [76, 10, 1.161948196910659, 2.127735010875437, 0, 7600, 2, 6, 9.55, 0]
  - [77, 10, 1.0030745875639147, 2.1125473944804325, 0, 7700, 2, 6, 9.82, 0]
  - [78, 10, 2.068214878687462, 2.893331308805724, 0, 7800, 2, 6, 9.84, 0]
  - [79, 10, 2.611476663032935, 3.127483690530707, 0, 7900, 1, 6, 9.9, 0]
  - [80, 10, 2.252181292860061, 3.0309148861619293, 0, 8000, 2, 6, 9.94, 0]
  - [81, 10, 2.395288721274541, 3.2095650674227993, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.107311521318434, 3.1874522666394363, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 2.4339877290392127, 3.2607195752244795, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.197273048777719, 2.9462343559628503, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 2.6225542848132233, 3.2528471588976497, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 3.011257559456406, 3.5929542943910144, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 2.8350588746096292, 3.5328509884167656, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.620049752398377, 3.4689706942376524, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 3.0694840620618407, 3.548415086361115, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 2.530785333677516, 3.2859629037494984, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 2.455394334466017, 3.193441965078655, 0, 9100, 1, 6, 10.01, 0.01]
  - [92, 10, 2.3918885983289098, 3.188313055007524, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.7522115493634596, 3.550327493077509, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.24816296550823, 3.0670593663554344, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 2.462773105527301, 3.1838210782249723, 0, 9500, 1, 6, 10.01, 0.01]
  - [96, 10, 3.0340674174814315, 3.5179247935353093, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 2.4625338991233003, 3.3867903473132266, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 2.89483204889641, 3.4433640682028077, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 2.8148131029928516, 3.4787734032638316, 0, 9900, 1, 6, 10.01, 0.01]
# checksum fnv1a64 b2a514be078acb26
