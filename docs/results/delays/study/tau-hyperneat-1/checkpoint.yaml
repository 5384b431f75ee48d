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

rng: 17974245710566517196 17000660059741782271 8103061789871694222 12582608951060834165 14702320833702951090 10465541122151344493 3255529855220268547 10528018261362824830 17495252559862219056 3026578350606778946 1635985687380004558 8360741273269676357 4828041892138251037 11291403787179374239 15719311956183867088 12644294578361267349 1320391903602967327 9127084177513979743 4048397098854548281 13808836199263210068 15007736155118091169 8406292162447176412 10284068113806819404 2629884806166144430 9578248909935219589 5180657668600349921 6384937381075699217 15808406370754384799 644281797929673292 17876569653469535819 5815487949978273815 16164536974099594074 9428684880327790107 9416643528444435704 2709685374299320085 374433123532307039 9552849459002111442 17337391905605161336 7637757671076341919 3032890662245119506 10639948637024654570 4610838965601709547 2369388330883862287 6216791945743475661 10343572592342210128 4832853858222755014 18161521555930160929 13155935765134551145 9874788073693255013 7449399123499973628 2623508977376194278 8300874695524063074 14243668843713432698 16884021841274488706 12376189295073805100 3997125304906431791 8374424091212082722 9956095948488304808 17474590882238114901 10136376301535373912 11005514936129839208 8004387695579814522 8428493978888076186 4294995384470357410 9369735967131609334 17262953389403989711 2485306476447725465 8287767001848081462 1422944261205733896 16116958081244562081 18394149153949388637 1941882923739951240 9158255714605653865 5552593779547574446 10043450547880086294 6307300459081828958 1329677286907783587 2658923783445935467 4142021360772669307 7859624394624085693 7964389404857518732 8584636807741647720 17260094985731547878 12842160230613299021 7283049565388117170 10015061088057581558 7219035127897686030 5579184252830830750 3163074272441985220 14502379513453000420 3422805465852206894 10823927038495190503 11202862583429622664 12784148406715405625 5418483720295014067 10719824795769261573 2242503141261999482 17725379480006309730 6472140923958030845 2859860910034901765 16805540357469086344 7039810423435829422 12473774088887115448 9240914849700713176 18237178912285894732 7403624360292056091 6800853615486865388 7338333364355621422 11441183094208045128 18332792339445476921 4111803871868026227 17340872918922624346 12048273978549899063 7563359214799252712 2026984107763912498 13418763342251753891 8393208537763908429 5107833012965951305 10127149700614537680 242565567995072571 3005408660088634093 4849615300996598477 17246425961632336404 5911375657210387037 17470437532218073430 13664213599198710450 6515537333034333761 16297393586269771811 7529864424834469288 15843346915230098561 11409689278228617133 7198626989224784352 2640205278330841958 16316899286929902028 17400010274551139598 1410584813365854352 1781233852150224067 149227329504046588 536707536825783565 2143036157644244420 3389508287308006205 9015608791601529806 10271441896959972768 5333099783526686442 2480079828747998935 2245257227503992136 11100298685980784499 1899998557714916721 9188852204442201176 9993981609146093846 13310924035551892907 8394496740748708732 6448604549784067052 17838387310467618682 12422428142144754431 15838024627809236241 3130753401330554303 12665442197277809942 7428477988592443871 15134305071035754091 17831657051513090103 14210557595150178001 16516078915413229562 6623014238609947217 5285192283159635917 723844303403366282 15361444898252782968 17313626923433925242 9791079325592528344 6568743826500480574 13724237749088023850 539259590640239737 5985783677813878086 9026624763074332374 10965633881610072150 12373224709745903597 10430693889390329511 10760290593932345130 16680128352176616136 16763841492320256633 10662333208900112289 11155332597770855357 12246249683981154011 10845888922881239344 2325919175923671588 17489113069027910435 8382374309551124927 3081623064419709889 9229388764126999467 6208177749495298761 3130010109554388624 15508397096906091996 8314168138685493805 5188335121541758471 2692412995732610007 9044866165826087354 13565116435655505350 5826474030409083784 15168716237007288536 9026470076212199470 8231075720442461032 14850479019543722099 10545337664273302921 4744151072311239570 16949429292439071164 8189020877042908022 538977266160973697 9972896332167942029 3859169429093605099 3981867427163845741 3139180701557320595 3814466643524739683 10122610547960449750 678497684916733936 17832116325237082478 1429980117592517270 11668695944166552633 57486339709582474 6293295871814689831 2060987371497872244 5499424964150306132 17646368737690101747 2793792534699834257 14743376867256616446 9767334756622739169 11686051181437403804 13628495991131813516 17821338571458280785 6021455002484737613 14865188654854204681 17307921643443029792 6269688912983617811 400405794708242993 16133275554009502784 18210920696037013557 1289670094569456757 8328704796915934791 13676910312414072980 11177869440890227629 17495666959277630744 8474702297706934528 11099085922392299769 2533000494983505455 1395835971071277323 6570141628707584376 13693787365238382404 13528860969297900322 5036654469987144577 5078626511780470998 7428233249252177216 17981074367158890885 6949207662476583931 17869744683285837540 1414908314072861894 3501355557391417939 4361372731339433426 17137168534321018578 4164829379235888136 16296178101218554334 9639961422604754379 13914046177343892898 15368458271374532631 12378832237605302401 12405101433828606872 13894105721470135993 16290780400909599500 15108079994953525142 1801771403084449687 11569938336280414847 5225504543557946785 11717094597261217112 2893110877755338634 315114865345981247 8535707774854375507 12521697063667780663 4513423885258984712 15805450511109146948 2275262833240174791 15981363554527095049 2938658719090633139 13263665410988640710 8507545600878785219 4295185131519290949 6023547149748111459 12390322287029650340 16991341383060441916 2943145714075144953 16290209417171251370 2339432571158537821 6906626874987936956 7267636726930396029 6171706642369787827 11240577228506410919 15836976768299372815 10991650969286280353 10690521971345957506 8263658715104433025 6710496942233338217 1733838283939311411 9458060347188429388 2739492537555113370 5915076510148231608 16207000681733091907 1425554014938918229 220302772590480327 18319291187823045479 3451821111513995515 11526603054562041237 10472568395517797659 5682608646602941642 16488717609808634109 11283842768562471415 212
next_genome_id: 10100
next_species_id: 161
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 11, 24], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 16, 34], [9, 8, 21], [10, 6, 23], [11, 5, 25], [12, 7, 27], [13, 7, 29], [14, 6, 31], [15, 6, 33], [16, 8, 35]]
  splits: [[0, 6, 15], [1, 5, 11], [1, 7, 13], [1, 8, 9], [3, 6, 14], [3, 7, 12], [4, 6, 10], [4, 8, 16]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4184868415497434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9618705589807423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.768204756220468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37497832040745455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6814396865607142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9176461123267051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2815246713379563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12920320448133615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9783670098329775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9274726384432666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2118298446824314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05541865091043191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8670275747404188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039146597876863476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.095127535232756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0195722372470715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31408592715563277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2937358660966076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.798408588463649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114792406574823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1163113155465672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03567131137048779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5949676689141612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6708747044784332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.313763651942067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4055144537744453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9274726384432666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2118298446824314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05541865091043191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9753630831244651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6339552892182769, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3382129867452524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.383055464160419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.10938094400839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25309659970268394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.750563707085693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.373924127754586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.747004839218716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2118298446824314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.937615874379866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7629329196745376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6728548279595883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6234181307875353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05046319645004105, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37763804999742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5085857615434026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9274726384432666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04627272175389652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1336279797764925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5452967926049499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8467215441560474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.375015351157828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3041424257222123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9806412768748043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.058078666331472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4906324658860938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1596371998894635, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003702709525233272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.206155187859633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0623933395132792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13176228573889626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.158981375969813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7629329196745376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1251544263269042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.93817906609498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937810583085624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7662124208730309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0690412273967111, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003702709525233272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35218884355130614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8701325269049582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4055144537744453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1251544263269042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2043165331792645, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003702709525233272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0335615062862156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8632130581387372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.9638817910025725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4674064579850906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.299840889540163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1251544263269042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.673882995492039, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.361304793540697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05046319645004105, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4398875728778935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.787335589879431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9274726384432666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11259709871665274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5661519421509364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10247746316374817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1251544263269042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46853301863468544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2580730865982195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7644289167416227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7629329196745376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8397368263498117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114792406574823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05046319645004105, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7270398447612054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3172937830914124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2921966206264508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4258421549672431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.274954252942033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3548971608876683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4184868415497434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4662009545354548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5188260170762689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4055144537744453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5108046201880683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2118298446824314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.00838057945838152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.703312812917237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.72516782083851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5011537012725849, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.50751619581805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8222015762051056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8511222949346429, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0388445533356478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0714427648498774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.783438753499614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1265047009124571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.942011326242666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27387401245682486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4055144537744453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9274726384432666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2973031241177493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05541865091043191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7608259789084553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5855852937790436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9885812443535712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1489645424733779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6942822100994045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3288270320437303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44861894311295986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8575796510735483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6145655491451034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19220529277791487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2241152625135596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35641295407660806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.118319116897018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38371685147960544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070921888043832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0055336905039214, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8094720580778332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.879087579146845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9094206458376464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.704160646389292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580376983918964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9832898985616702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.129199727502806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11295056588495217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8505736120569043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7637703621976155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9513393367056775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1454623075904233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2277776288406062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2533170443004998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2619954408173502, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6813581774427258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.783888203550604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1053535591269212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6079593125220352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.323951031507863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.758961445677643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06156948805583007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6907608883395383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2961384744662356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.604961000158366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5056300442800348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0860780710315054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2277776288406062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0948387238248098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3964074505208244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6886170528280814, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.097603455162611, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391994538997024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6073603483944242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.63360847809603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3768624253273396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2817824400599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46297765610462877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9803545607711515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2410894954673795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2712856035541025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4059778361837934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4012864092212446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20496965062279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44861894311295986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7895206415525305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.955499620073116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0300601994119667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43177222464444776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4911860791991636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.999668170472388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8089834793375552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1624192736745425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3905504780807665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6813581774427258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8133878515627624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1220904212298684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.783888203550604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6079593125220352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.811961302098236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1699592476632912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5312516504103592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5205100836442607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8639586624884034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.071153130607755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43462626970451385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7694107266197423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03442848756487976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1282416291549624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8181725636695867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8192041770447553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31129618639671636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859830396456894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9803545607711515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.05960196531356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3511079735633487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9150009450601815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6907608883395383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0255795138398072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.33662366728109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5437571705194388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2277776288406062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7202538349743036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5145936372681998, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08200778903896355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3288270320437303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21635262373284803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5581880785797786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17714595101116798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8492727200712799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.494000860360514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.024130555284156037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2877618614105215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070921888043832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26201321911829517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1331389636339166, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3260332351362136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805807592911316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12334091277909587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46419286953197847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6444681332687539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5630786243850068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.52705712100505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.387607455582118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.910718303294025, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6942822100994045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.19900931015699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2863120592517838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.755815698130709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8192041770447553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2919378518133434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859830396456894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8901723296478333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.494000860360514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.758961445677643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.043904644005071214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.716320005972922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.684673968241973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4244344925722603, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7485602232798902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11221801886861084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1257593444040395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3447914369828294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7419329806738914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17331813142887476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43505870510737926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1641300508599806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0442860436815784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6875412158933951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4175084361874015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.918968188269088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01724915578860592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7420203913154297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.287393302481743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04426072319885241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5081217375903924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7598333715477764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0568409996685444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283643480716375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8128115239064693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5421842289631256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0075574460030046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07671115383855953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6329433496446537, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1857385688924706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.287393302481743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022920757774556266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04426072319885241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8765243408857065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5081217375903924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1776609614065972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8356768965322763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4068635779939003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9336637564013415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.054024704199116, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2985585820946697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05270393023374728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27476977962720517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7344930074891982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33073727873859193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19168479402993954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4106059480004911, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5978991096633877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11221801886861084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8608090276360668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1131817919531115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7224693152776951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.454475366334649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866660505015067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4175084361874015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2183722764211193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6079515682400969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.870452521223466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11239904754737234, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.760402339342688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.659627306881795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19517383832410112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9015008464598846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5420435153644166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241921427996727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6370977071459435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19517383832410112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1604823534027502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.703876151839978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2600730308526544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3049584767287211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7558428557678851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08773247704359255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18394394885705823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7919402381510116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.55571612839779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7030399852957303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2759260586652851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.938226524267705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.845616647576119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9160235257690401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43960247342173575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06947087211160241, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.84459523744412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7963969064095853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2982443560322953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.251664233475318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.847157623919909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9690553238720909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5563271750534291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0062659572170096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4214445875456041, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3384111593011504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6780373224210847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04370638188534692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5081217375903924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4060563706786784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4709453514104631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6974780724587195, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5181724667300072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.054024704199116, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7222930459416352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7001310183804169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.900062741854925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8534295470118297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6739103238253213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13804574409154957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6239653691786597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8608408505952754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18349815917686763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4175084361874015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22231331687540185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3676653525227103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2601484363702378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22024219751489216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8995018444852172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7473527978130393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5833598491085779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3049584767287211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3520295898019923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6875412158933951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7981571736501569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0355650412099684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2663397511434442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.682164021388139, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6891803998430526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.046945930364625466, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.618080112715512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.224984502667469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8654508533568583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5383883484656264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.839227694316519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5968574635868271, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11000807595352269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.635545714926039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11221801886861084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.287393302481743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.106955769233673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8070835510972472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7224693152776951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.221991088199037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3957162282557902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9004301070142046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0978160835855433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.110140147840312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4068635779939003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5142775602202616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8916152229393429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5584439221520386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3141393223600488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.16529281666431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19517383832410112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.703876151839978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5833598491085779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3250550277401487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9113109702986821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.405848075233075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.067697108736216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3128660361403647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6393690626818311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5567457950060168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.478560223505959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.193672788696016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11221801886861084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1131817919531115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7224693152776951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2414988997814829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4175084361874015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.864964769447166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4038016960752664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1802822335737833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.30358251680098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7084729158246468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2378876828591368, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4041654781011341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241921427996727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8654722375234845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097093921418958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4345861835406269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19517383832410112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9241734748701709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.703876151839978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5833598491085779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3049584767287211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9113109702986821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6875412158933951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7981571736501569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0844540139048604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.928592388658812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2128625542962808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9086393241247457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.577302499086538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5572479758093758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.687314217782457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17593335306487384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.128528873498651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.928592388658812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3208424173314633, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3284246713637424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11574797923583541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.955809648558122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1809050723904011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.050774580304922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30106010516493287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.954838914466434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1268594858385346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8357568840173358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.304731877352728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1732823218002992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4401036184601184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5884547972554839, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2894535803545448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20498305126433403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7258344106654917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1549066808458877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2274272786384315, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9981149252885326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22899266682025488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6157163628120224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6372511160628951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1979674092343784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05120880289019342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818821610248842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8873560135818289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.928592388658812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9754542453322699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9652520654740273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7777760385930947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.053363242167679514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47769171140771816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08254655610954846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10487949967256793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5736895400128446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0944537103298602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.039347849043468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8706759139405276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6527241350625359, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4238284561563146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9782386320527487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1901513453888204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6371576693818573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9069492595778809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7841001030760104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19814668157347637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4876397114198623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08139934051609377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2011267665412835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.59538687190031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2569629978013985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0479654208485172, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1642358720535975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.8006951678027545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35717226424889353, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7974846343650652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.133586714277278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08717165996996667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1389854137508027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5677730139227566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8357568840173358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.936814778971527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1732823218002992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6416997555378676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7951612330249307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6545311384619343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2326378388917976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7590160484088913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5460115183071452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.31179163692326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5012479334225418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2581516260796874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47769171140771816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5974179554870168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08254655610954846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7806338593648731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.639720178418328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6781810109234709, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8789143076514294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18400424493991863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8223516789524308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6455255496167007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8502006571647234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2130123129330626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1549066808458877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2189516146848542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.512884354406369, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9754542453322699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.31179163692326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9133009216068888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4589432074378163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8736632282900347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.281373216610527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08254655610954846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8357568840173358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.039347849043468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0317341009070207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.867617956538136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.31179163692326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1796201496230037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24261060624457567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47769171140771816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.356402890724955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3077517599320981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0974123124282475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6960117077361089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.067592772028302, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.039347849043468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1732823218002992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6759529412020957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49418478360410123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.633711769285003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8531448201960963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696085526189522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.612197289038466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1536712542351828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8925914574910987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1549066808458877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2052474471337495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12558814236409183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.27630488938029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1207963412327966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43517225670835746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1549066808458877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24941576660576903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.481508912985063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.12333874504493, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9754542453322699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.784505962891847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.053363242167679514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47769171140771816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10068506223077134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2181627395305927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8357568840173358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6765759621987364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6719287610792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3079404272482351, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5304863392499309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9849862058026395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.210725773956654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9679734347961505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9802573541095636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47101526145359196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6909296917515301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7749862031072565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5000517816156665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7552239642968925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2748306106913314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6149919549356959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.559371637669184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9237586552143782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.815408240648509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.826272114272681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7957854059857072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20343864477932438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09532422450443478, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4385490647877808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.98840983658876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3428081387731754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.223740797778999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2481618621867128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2102000595535596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6490561150898353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2102414673476423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3171926460312206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.930790828621015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03677722434221675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.9956275477227985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6651130620553776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.438643198144486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16199705552272164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.362318044517889, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3181025329027034, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8693535724999704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.03862420500915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5907923936520092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4556508784503666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5787107886797795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7332089097958607, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.8930014436798331, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.8127767040655494, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0469639689105439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3492336834722185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.866435697725184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9851290551261476, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9945895090704526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7562016597252722, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0739077257736063, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.6075499358101937, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 0.8426435145530312, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2661451372765177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9639363957552691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.61694972947376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5684091290697397, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.127681287127534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5539626764187271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1773661861307223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.610275437351954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7535549993550174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43046483216258435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.7551011564416032, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8147495437227957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6471511665216121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.7636452598121463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2382363006957458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.849379787517859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.062950177540996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6594070909041885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6270622598565954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0015357360626463389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6958599537571992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.6075499358101937, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29294661194970995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4557019513182985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0469639689105439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.708507480374508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.280447748398765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7033426499813458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5948630239022061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4687959166962643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6779076724177595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9945895090704526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8103223360525207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0739077257736063, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.6075499358101937, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.1734198168136885, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06712269774465807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6744995409996741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3957527057336625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5530212994316087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3823099185111527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9611761634141444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5935444998495507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9716880446013144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.829695431863667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04040714296962078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0987461703350354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.036775184822538165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0316025060766445, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 0.9873999955681529, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6351936730549084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08559510126048842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0469639689105439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6195605987940971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5734243329128751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7577133851727533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28283097172410887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0739077257736063, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: -0.5581418411534165, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40435778234741215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6131809383989635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4557019513182985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0469639689105439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.10733703266775163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5948630239022061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7121799628870846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.787230804215631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.07052133775060698, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.1734198168136885, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2443965563183155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.458811934734465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.945479051922377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5461920605163773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37419769985691176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.419534642032763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0863537808124617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9360205236070714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: -0.7255367190415922, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29294661194970995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9773499212161401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0469639689105439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6024039971505046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5948630239022061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4687959166962643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8890088059507173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4132946453828461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4361780551403205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0739077257736063, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.6075499358101937, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.1734198168136885, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.168892717778469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08618649495864508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4635661652260947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994313770294392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4380136369123091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7552252641120021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3821854825049715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4129504411359057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33268459949087625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4786572473487487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3448143939569785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3714811475071185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7780088564228105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9145873388618492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1613284004005724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43012014177672714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4129504411359057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.96836382332208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8042362039460134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4184479343015146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3470382709771935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.109816409380805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9145873388618492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.184067473264288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23714852286403482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9398056541694517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.226799665385798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.035593889328048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5271295195164034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0356734579587163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5519538132020867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.324557817972466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6716197067713173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0422578273192933, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9923869099954077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5457563521454842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3906842613317347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.702810290353747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5080214880842373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0933031737954768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4129504411359057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2316036719227903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8042362039460134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3821854825049715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3803484767865557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3585550114184577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5283902741542783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43012014177672714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23071271421260453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3927017740786847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.939230963103258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2639459425356767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0716492587632316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7552252641120021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.575223541948854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3821854825049715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5400105542397484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6204113027840941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5604427530215644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3282630586122083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3498080739829947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7613571743981637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5277187748697059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3470382709771935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8276925884153333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7715194468340963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.628763705307491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6301055777528127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6145055556420678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43012014177672714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10662235584935642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6639442350541147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6768497614625856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.100839847271652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1802956714929358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3470382709771935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252558639944395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9145873388618492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6145055556420678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43012014177672714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0584661582764667, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8042362039460134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3470382709771935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1272902666841118, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5555892010237824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.454175301298303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6145055556420678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43012014177672714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7460419567459318, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7655441114891935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.844023486084735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.233897223467389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9417006002976582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.631308176018722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38537628400940793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9145873388618492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.077570737058086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.157102723676656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6145055556420678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6110764012158224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6712538553000248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.234902662286566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8537548039273055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3821854825049715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7030034869833459, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9145873388618492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2824553399229417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6145055556420678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4129504411359057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7552252641120021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9400217864901652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9937633719719705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2799391430285634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7770644948744774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3924770243299727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3938975614406468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4129504411359057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4552805841516294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7375500382884654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2850783983770122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.41324047692336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3821854825049715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5062257506345205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.929194457818574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4939625657642024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3004472821126857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.999780993346286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 15
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016]
    representative:
      id: 9901
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.003702709525233272, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7629329196745376, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1251544263269042, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.114792406574823, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.05046319645004105, enabled: true}
  - id: 95
    best_fitness: 10
    last_improved: 89
    created: 57
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028]
    representative:
      id: 9942
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.868205072989512, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.354238654210166, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.21657671555429592, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.42879624228916396, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.0011918429547593, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.05016108206358205, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.28419141008102233, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 96
    created: 64
    members: [10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9944
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 113
    best_fitness: 10
    last_improved: 87
    created: 70
    members: [10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1549066808458877, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 85
    created: 76
    members: [10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
        - {id: 15, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.25660905249137217, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4460585798464398, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.13761468459212, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20209058828400717, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.819549779429153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.12128838860079924, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9377365002883497, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6066835470284224, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0417325045222328, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7573554749394558, enabled: true}
        - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
        - {innovation: 33, source: 15, target: 6, weight: 0.9927881536035146, enabled: true}
champion:
  fitness: 10
  generation: 15
  genome:
    id: 1551
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3000079933066502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.771313983976054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9150524966587318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056869023228448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8034239804576662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9043276620015945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5565782697731406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26466256740385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6302344242490925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3541826757472837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03312529660786727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3789117073207657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.516583322302835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6551806649179304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6318484406366378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8986862363727979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.532712693413483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7636684679146512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7758731743781526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2917166020581725, enabled: true}
history:
  - [0, 0.05378098302763967, 0.0007863593947814405, 0.0055573650489358015, 0, 51, 3, 6, 20, 0]
  - [1, 0.511042514877712, 0.008324367064513793, 0.05320018135573016, 0, 124, 6, 6, 20, 0]
  - [2, 1.0698121284582507, 0.027019340338659478, 0.13780030064861726, 0, 256, 3, 6, 20, 0]
  - [3, 1.0698121284582507, 0.033176312482489735, 0.15875617460555716, 0, 300, 7, 6, 20, 0]
  - [4, 1.0698121284582507, 0.025162865203725224, 0.13054519936497763, 0, 400, 5, 6, 20, 0]
  - [5, 6.416917574814377, 0.09254630184312262, 0.6501754757336967, 0, 501, 3, 6, 20, 0]
  - [6, 6.416917574814377, 0.2129169289833425, 0.8347087469661297, 0, 600, 2, 6, 20, 0]
  - [7, 6.416917574814377, 0.17230295206483984, 0.777164165730738, 0, 700, 2, 6, 20, 0]
  - [8, 6.416917574814377, 0.22058968677664997, 0.9356152447081754, 0, 800, 3, 6, 20, 0]
  - [9, 6.416917574814377, 0.18449316942978572, 0.9324538593133133, 0, 900, 5, 6, 20, 0]
  - [10, 6.416917574814377, 0.1837900643526962, 0.7874239998194784, 0, 1000, 4, 6, 20.01, 0.01]
  - [11, 6.416917574814377, 0.20013513647233372, 0.8114744793029395, 0, 1100, 5, 6, 20.03, 0.1]
  - [12, 8.024196514212713, 0.6886614502486679, 1.578831943716417, 0, 1250, 9, 6, 20.07, 0.06]
  - [13, 8.213962425691651, 0.8460737883170689, 1.6926331470047875, 0, 1340, 6, 6, 20.05, 0.03]
  - [14, 8.483033559696128, 0.47632893952746985, 1.4780127389037265, 0, 1483, 4, 6, 20.01, 0.01]
  - [15, 10, 0.9942193888101073, 2.337192365659756, 0, 1551, 5, 6, 20, 0]
  - [16, 10, 1.1622446633303967, 2.35515984800923, 0, 1600, 3, 6, 20, 0]
  - [17, 10, 0.9104396127839567, 2.3272069542721985, 0, 1700, 2, 6, 20, 0]
  - [18, 10, 0.8100490158404426, 2.0110061000828567, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.0341845570937402, 2.067560351039467, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.0661491928224354, 2.001781796622481, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.1155735005840421, 2.1806987395554316, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 1.1831210867320765, 2.416925472374797, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.3713645206864218, 2.584842676248483, 0, 2340, 5, 6, 20, 0]
  - [24, 10, 1.5334851074682034, 2.8407233845531388, 0, 2454, 5, 6, 20.01, 0.01]
  - [25, 10, 0.944740363604556, 2.2015788195065653, 0, 2549, 4, 6, 20, 0]
  - [26, 10, 1.2305202661378036, 2.3209916332834863, 0, 2661, 6, 6, 20, 0]
  - [27, 10, 1.1713618508504107, 2.441635523918955, 0, 2761, 5, 6, 20, 0]
  - [28, 10, 1.2925717274300328, 2.6547948442171307, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.0332035307517737, 2.1825728276051652, 0, 2900, 10, 6, 20, 0]
  - [30, 10, 1.759552559671227, 2.7703597193744347, 0, 3011, 9, 6, 20, 0]
  - [31, 10, 1.8904421914333096, 3.195514554381663, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.4617829159178424, 2.8728832199195815, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.1164657050694946, 2.6024973400561158, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.3181817636759257, 2.7876403159179346, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 1.1652663653279234, 2.5676003808204264, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.2941004365190683, 2.572087848595561, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 1.0159788086296764, 2.2577754076163608, 0, 3700, 7, 6, 20.01, 0.01]
  - [38, 10, 1.0807264715880676, 2.3463928181737947, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.112095868943983, 2.5146077362907584, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 0.8279794192337439, 2.2336621931378002, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.2413548212692271, 2.7677702806675724, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.1646307125933144, 2.5216160632501197, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 0.8232009586764216, 2.2223533446503527, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.0378411419162632, 2.3233318515951598, 0, 4400, 11, 6, 20, 0]
  - [45, 10, 1.258942181365722, 2.560634312996441, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.2097694247951054, 2.517691948672898, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 1.2121208437373143, 2.774552467568277, 0, 4728, 8, 6, 20, 0]
  - [48, 10, 1.3879916251939182, 2.8736675903873525, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.2090362229813123, 2.5234701601699894, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 0.7795527660435669, 2.0967910965812617, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 1.067599504794519, 2.6409786571591383, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 1.187570852806817, 2.5625180022094614, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.519018441140848, 2.7400930870222413, 0, 5300, 8, 6, 20.01, 0.01]
  - [54, 10, 1.792097606725928, 3.2568233403300124, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.218616609958672, 2.7114265456805646, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.3472665585686556, 2.6889560973737856, 0, 5600, 8, 6, 20.01, 0.01]
  - [57, 10, 1.3944932525116056, 2.9583615621561976, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.7779495269568835, 3.137413055678126, 0, 5800, 5, 6, 20.01, 0.01]
  - [59, 10, 1.5073831732942404, 2.903641762297014, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.9936435594180238, 2.164437866517928, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 1.239081555453794, 2.4294999272038824, 0, 6100, 5, 6, 20, 0]
  - [62, 10, 1.2497198096036812, 2.4415430312270345, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 1.311627746844525, 2.627066410221277, 0, 6300, 7, 6, 20.01, 0.01]
  - [64, 10, 1.3806685580815454, 2.5775881103943457, 0, 6400, 5, 6, 20, 0]
  - [65, 10, 1.5262173195135353, 2.7396687510236357, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.8891287762085807, 3.1595225766873467, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 2.0060637896407623, 3.2877399639264695, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.3438834282803576, 2.525729264519384, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.8008069200243038, 2.955943940482308, 0, 6957, 7, 6, 20, 0]
  - [70, 10, 0.9467541110982584, 2.228655712447626, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.236480370622837, 2.350610704940026, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.494139408494679, 2.5376153252236326, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.1871025705996465, 2.502533542438537, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.1809000469741804, 2.4917224987763023, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 1.3759249578201744, 2.7024450964507585, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 1.6057351366207098, 2.8555773909773543, 0, 7625, 9, 6, 20, 0]
  - [77, 10, 1.3559680286679494, 2.519542297528462, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.3306671713625555, 2.6967273490640338, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.5740398701190998, 3.006678559216131, 0, 7900, 8, 6, 20.02, 0.02]
  - [80, 10, 1.6102837968473518, 2.7141905491507567, 0, 8000, 9, 6, 20.18, 0.18]
  - [81, 10, 1.5698313466419156, 2.806438981931085, 0, 8100, 9, 6, 20.25, 0.2]
  - [82, 10, 1.6957895094538784, 2.974693491744588, 0, 8200, 9, 6, 20.13, 0.1]
  - [83, 10, 1.8214619386249153, 3.0228781032490395, 0, 8300, 9, 6, 20.12, 0.1]
  - [84, 10, 1.7842733278210847, 3.147413045161321, 0, 8400, 8, 6, 20.26, 0.16]
  - [85, 10, 2.128574261957545, 3.1917110609154298, 0, 8500, 6, 6, 20.21, 0.15]
  - [86, 10, 1.527057600565972, 2.8986867325164374, 0, 8600, 7, 6, 20.27, 0.23]
  - [87, 10, 1.860698707962956, 3.1881912045058654, 0, 8700, 8, 6, 20.11, 0.09]
  - [88, 10, 1.538195186689543, 3.0166464337813226, 0, 8800, 8, 6, 20.2, 0.19]
  - [89, 10, 1.4575649452164074, 2.8478391718842966, 0, 8900, 9, 6, 20.11, 0.08]
  - [90, 10, 1.633860154585503, 3.0817035622459117, 0, 9000, 7, 6, 20.23, 0.22]
  - [91, 10, 2.0564552917655994, 3.4271939940552265, 0, 9100, 12, 6, 20.17, 0.15]
  - [92, 10, 0.7788673401837114, 2.312967368887129, 0, 9200, 8, 6, 20.09, 0.07]
  - [93, 10, 0.8920402597370146, 2.3038631148851914, 0, 9300, 8, 6, 20.26, 0.22]
  - [94, 10, 1.2121708400819253, 2.618011924625697, 0, 9400, 7, 6, 20.17, 0.14]
  - [95, 10, 1.682506292780287, 3.0168887638143027, 0, 9500, 8, 6, 20.15, 0.14]
  - [96, 10, 1.758789313461168, 3.2036257020673604, 0, 9600, 10, 6, 20.21, 0.17]
  - [97, 10, 1.2358285202580603, 2.6710265246942924, 0, 9700, 7, 6, 20.22, 0.14]
  - [98, 10, 1.2228552882452093, 2.9513501486912057, 0, 9800, 7, 6, 20.42, 0.26]
  - [99, 10, 1.5619733548651282, 2.915354343905724, 0, 9900, 10, 6, 20.12, 0.07]
# checksum fnv1a64 aad2771bca4ca493
