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

rng: 2850687757520510822 427719622103465033 2743152504349238689 813071877271400019 2491880990667947855 8146865246483177420 6598081731400074430 8661015443312406801 8093876888218243028 7001855258225630476 541264830482924858 12501850789317305637 9224000228156938619 4995974293195194841 9855759238425751254 14320386277187457931 10643117911250911893 11208661466109768965 2591549161991661284 14820703360686501674 14372906969227439795 12609468444589590947 16615096697494509243 9281333229558224434 2888081981080204913 13607115140581436472 6013400494557154276 16493193733377241742 2609572570346205059 7095196497783828635 1147026597157466266 3249274860521111781 7040165651295097033 4239440641716258496 995907230482544693 1459054658126276995 11601287228916433154 5236297011796677226 8088160821197217240 4348936917457906032 3981608741933606149 11601179320513116296 16848599921434331939 17681393858219707197 4585884089504230677 17725636108000914289 1237503069480982774 14340878327216277016 12538440419305807813 7593874978328509510 6994229505509067453 8860192610480112867 16274988589336788612 18272749022085764433 3795292126566632807 9063642435527658359 13140361097895188513 1746378893035646809 8965363568694525826 6019496311177928061 3454556529810787986 13831934028130703332 5373140482376941242 6854200578716017678 5543572835927532140 9046225579082987183 3677778038597946146 16245834397311491403 17386184773078952937 4013047347631384082 13766085442247698612 14258718400711040006 11783672725473386704 8496757444099144299 787403584583795174 837379295063050364 11498185327964861660 4348880301200944199 11085096189474045833 13063452538432001767 5429875914223654232 18364227672282600517 18019512904157020964 2520174472219389926 9312489643919838184 560528358407558535 16725097180585583549 16347788873938544618 14469433519737202701 5033391159516230249 2937141159974388509 6003210211267722562 305195733689458956 14317328214400158091 17559735296171391165 10689891427839263102 8284531313346084396 17906038124640886992 7337738301500852276 12833682326217738227 2356009234669836777 12870608495009331501 5322992259477548578 10086106584979426083 2781299998929597716 16215296316574787398 7328943046156699760 1430644330597639838 512910727750871355 2035467275706859501 8524022552135945085 14231714451161204518 10617412326644279740 17446561674957407011 15259213341751385293 393423431812994465 350124342206595326 2399819145421953579 7990941435611262235 3829447607924885938 16920626834256493297 12203800315884085466 14724480586490306980 6612920824894647246 5373074758755341478 18215367945243526821 3308729714009407277 16584704613852173691 11467047417116231650 5750655155692025630 14873406519512269266 7850281286335286157 1761786246394617834 11704955265195034357 8123288379814979136 2369760099062378232 13979640128506187185 17673706597880731251 16834917857508906423 2720808336367854083 15747952914381100842 11852129569420009651 484023258649099222 17939249337079553838 6696991364528799258 1521932887782719287 10615189114349413181 3220780346790300053 6768809001409242918 2701343446109041743 5226080811746934172 11352425905002011558 3646524410014963700 7726217021783512021 7424908423370953827 12701646627204709810 9130200234347520521 1925556504869651258 16552278101474758083 5829527697293882854 854512575147521874 3589369102645194253 1392311284082580560 128715206366884803 15292925680123317472 11206586506361327847 7076478742162351159 17858691552118302194 4827884873227576220 2924688652322270144 11347131278691183609 2698550370001756033 2128389172402407832 16700889426297744810 2596340703104188673 4743150726073567366 4976255907381775736 9667276004965038130 11213208536135602628 113789722015029634 1605239117430875733 8586390470933237634 4324451836354698849 13989437873261294702 16311894816827965066 18097062125702098626 1569836351012611299 2877905778233438904 14009752870001650993 17471353164011874543 10528064182274734807 2879953691571660299 10292954029817811422 2610673068618673517 12917100768478651855 16459615928270393953 7470306323540949620 18215427018990461659 9314070054669044083 10508218013376576069 17436691945984006853 5783760386107960428 8540171181466777531 5313704149376754768 15685615894018928384 9573885458892288371 5739411473156060051 4454103936012697958 16094383599845623485 2065451789217501377 7677008529936594400 16788478323562800126 4145605081467707970 18401675470839001879 5120046332586949638 11230685843604457286 7305036626014573323 16678959077251770983 8121827061166785599 587357054101499892 10390248142356292365 3688562343385550826 3782363292991170091 14895637458909380781 9201252373285516380 12665773270487660346 8760238274585170011 5616940205312435256 5500196968235350332 17599609701039117975 13360530867453723558 11326969652165441672 16465909208665804538 11783493327879349708 4118548028423951984 5024078935336528337 11160977092482869462 8027245840137561012 17395850570900930394 3712355051073661110 448209536907772461 14710266516297798138 10126071905185575461 1079392081469959631 9757478309066758578 1000527089971694998 13934921856557161100 2604097129213287700 7619933451547679322 14136599234716859712 11819648900704108270 1036223401801929097 14690316632242561157 277374781862646977 2981472397345971096 6159928494503446565 10249859959531202049 13643134036363039979 4381693195690006280 7046927626101247418 8309730582063384606 11329467528631180041 12507926930972708816 9958090486113869118 13687865191102751864 10208943422269132044 1976435973961498189 17131099237714889595 9746459069633121592 9770311940530149881 11970583386301166549 2649984357127778485 15835418491373420307 17794589964215695186 2608843538315412791 877889210230142523 4347732553697680234 7734191974439273888 3534801986389988113 4211024357895054364 3772703584480650793 16268934129532863952 18446241363512083870 3682383878849505828 14086037856674242393 10607881696394738857 12747726126614208193 15966156929329498530 3440140785918447795 5166720940897599575 8027773468269399521 236005771320297552 4760866550845468928 9127325843940754438 11724726785541375371 14241318928849806259 16806745452468595558 6580918300675728373 5291615164848015979 4855760025386945443 3141128798073711220 2045051849307019857 13404548565011535737 6623595749642309485 10785378479269715768 8363276729182892226 15193645220896724471 4867725376206933835 12609904380854427383 18320391212608990728 2475145654105342628 11374578505956946433 261
next_genome_id: 10100
next_species_id: 154
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 6, 21], [10, 8, 23], [11, 5, 25]]
  splits: [[2, 8, 10], [4, 5, 11], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34029760188541425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820542763511079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10433652671255267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3812558812521527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.531480940899766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6256378904786306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40445068105396553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.010435058741986136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6297293435881213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34772680253255545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0816941555986465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228554869916405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.249221202510363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9067216720897981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.531480940899766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4210967271294988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0526252372311045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0667435746881757, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2641844335848713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1138513435716826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34029760188541425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820542763511079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7796837385725535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16882161865742645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3812558812521527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108434331748769, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.664297192776041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6256378904786306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7081237416864505, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47346659651305256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820542763511079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10433652671255267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3812558812521527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6427381681235729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8354612417031884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7373617162293243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10566899490853404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.722210670237434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26020247353866766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31532308706674905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34684220010686406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.043372788200642054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10433652671255267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.095614617545769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.531480940899766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9806836603158746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2085663849455814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34029760188541425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4926933197870729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6688362789105622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4413427047492215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.574009155245828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3812558812521527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47688669574366765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1587396694758203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34029760188541425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820542763511079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1999964157546198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10433652671255267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36792864823961297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3812558812521527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6669033058101979, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9162680390045707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1384278120299518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4176981915674093, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6256378904786306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40445068105396553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1767856266569345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34029760188541425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5591121234482875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3846388194983525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10433652671255267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3812558812521527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5877533081707016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9185958097168793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5255853729961208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0667435746881757, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3446169925634799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34029760188541425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34684220010686406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48082021172411027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0769990284737947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14069472418556025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7259260199520285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7298433630719517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27574269330140794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6256378904786306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9770065468216845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37351472814460224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6974847379717978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0970102084032034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4239551637191776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2313660015715515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.774890604148665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0949767032562345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230472941948504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06264224008056232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3681138089829932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.060569719962997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3016492184976586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15905411435226224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.617767250555574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5960899477527468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8380004235363689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7548195669482551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3973994098427582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24001736137582852, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9770065468216845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37351472814460224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5542327890943909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3066158043527822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4239551637191776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2313660015715515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5736986453301269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0949767032562345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06264224008056232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8571248151072065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.060569719962997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7091584766656063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15905411435226224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5776788979219414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5960899477527468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8380004235363689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7548195669482551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7353201640891922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.312205395615098, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29313578462154233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37351472814460224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6974847379717978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0970102084032034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4239551637191776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1431404032658514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6038187652911275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0949767032562345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230472941948504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06264224008056232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8390971266789993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.060569719962997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.045828197649270874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15905411435226224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.617767250555574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9518813439939222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.195922727985161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5215442288843286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7353201640891922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.312205395615098, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9770065468216845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37351472814460224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8487213822792183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0522523411095346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4239551637191776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2313660015715515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29118810022567165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0949767032562345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230472941948504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06264224008056232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.027064554547935327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.060569719962997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3016492184976586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6310721866233391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.617767250555574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7963924520699357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8380004235363689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7375461554934724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7353201640891922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.312205395615098, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9770065468216845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37351472814460224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3840855643403152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8486420481756342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4239551637191776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2313660015715515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.774890604148665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0949767032562345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230472941948504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06264224008056232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8390971266789993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.060569719962997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3016492184976586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15905411435226224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.617767250555574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5960899477527468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8380004235363689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2813455350489091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4026979897997949, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.312205395615098, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353139493105806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8346057774222111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6479756265313581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4684188688247275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9361938648623116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7437609225951529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5137962775393254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353139493105806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9420450286769689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8346057774222111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6479756265313581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4684188688247275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.358548926563556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7437609225951529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.668348058371419, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8866506780186205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.675046903549555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1168737385036729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3987135472271404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0294700719823107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36381699512851917, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.130432241290307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5235700579821654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33986059564847865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06041909715373839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.549377203097156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9691263937173025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5662941315319645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.308244770821859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2241678587651985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1061051142248892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8769131046477776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1751205199525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353139493105806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33291537493150736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6479756265313581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4684188688247275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.69880555287701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7437609225951529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8733695820915517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0481878198327688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.455207315061139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353139493105806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8346057774222111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2133868006812395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5363555639421587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9361938648623116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5868441436094137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5137962775393254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.385114171165032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353139493105806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8346057774222111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154689589632049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4684188688247275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3693802845887593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9361938648623116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7437609225951529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1669116263801014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5884431894596753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.492874603026442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.832836169804547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9184707140545333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3217151390498757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2684301254570207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1003059586640396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.549377203097156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5107164674962348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0931655219803267, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7621761651755845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2241678587651985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6869422569811674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.494369794386164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1751205199525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.197136287270684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4370716229867197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36381636241888626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3751589607493082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35791077775021907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.150333278957822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01649857932033172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8280325011630807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9361938648623116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7437609225951529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7227782816705381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9519049648244287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.027561548009026, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.903584449566264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3529664240657526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13035822834913985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8346057774222111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6479756265313581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4684188688247275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9361938648623116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9003914177552281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5137962775393254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5029899194218084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17034069422846854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33986059564847865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06041909715373839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6479756265313581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5107164674962348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7621761651755845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7437609225951529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.035851412333746335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.494369794386164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4246546372766538, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.382465284716043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9184707140545333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35125521784326885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06041909715373839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7926296960206262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5107164674962348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1458669619630057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7621761651755845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2241678587651985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0528825807532707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5489522978812338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.701098515063971, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1751205199525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5988237422645875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.938876073559837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9184707140545333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353139493105806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8098933354427844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5546470789206674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6479756265313581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5107164674962348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3008953681549644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.105367310259398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3029087567697971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6869422569811674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48076722179418674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8277144345861902, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.058296165007846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8614454879779675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37096463998584916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33986059564847865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4754261342099864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827356143454163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.549377203097156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4684188688247275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2177112829131223, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7621761651755845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2241678587651985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.864641739531498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5137962775393254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016905464458479624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.194292751820195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6746180879741484, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4377007579688581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.3758627903979335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2255068202051415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4957365907680793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3808070619424011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9230312085323329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04695520961066857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8678676294351289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8476797431503376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.656429580683095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7488188301188659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.262787677480672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9695861290141061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9770561623943752, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4377007579688581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.3758627903979335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2255068202051415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4957365907680793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3808070619424011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5800995401029487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9230312085323329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04695520961066857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8678676294351289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8476797431503376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.656429580683095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7488188301188659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.262787677480672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9695861290141061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8118852049429242, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.3758627903979335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39892643488129176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4957365907680793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3808070619424011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0045724638975955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9230312085323329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8405025153365139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20622821100650013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6812553576357534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.656429580683095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8042554061421057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.262787677480672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9770561623943752, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1836159684618042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.476828989021426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04092695799485191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4957365907680793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3808070619424011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9230312085323329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04695520961066857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8678676294351289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8476797431503376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0063719158538678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7488188301188659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.262787677480672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9770561623943752, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04560468613176616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.197083104349292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2687969893580454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4305250641297236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8869906458321037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7133118320335856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.86335602369422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3040605989387215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.318994779013041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.454817603321076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8785126442692504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9673138394738158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20251113838057683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.245518376724335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2255068202051415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4601479388753766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09981380072607493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8447223258998839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04695520961066857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8678676294351289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.318994779013041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04880364107122048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7488188301188659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.262787677480672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5626530066301672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9770561623943752, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.77927792232297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.197083104349292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2687969893580454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0968211364207448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8869906458321037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5670415221372225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25808148681224224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2021050421822577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22895314136571765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7133784574501028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.318994779013041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01733122052953051, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4477691804150443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9673138394738158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31752021582555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7258942527369767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.197083104349292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2687969893580454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4305250641297236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8869906458321037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4911949536502378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2021050421822577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5363171467759766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.880593047324462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.656429580683095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9673138394738158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6972223232620758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3966025808697677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.28271045479698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.152427906176552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43790167926885964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4957365907680793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3808070619424011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.843014913042597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33510952248630027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6943818178785157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15479522961733405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6966276122331365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8476797431503376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.656429580683095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9658098760518428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9673138394738158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.262787677480672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9488388442996667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.197083104349292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9890595162257897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06045165969437366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8869906458321037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.718442216065026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5018658715459711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8405025153365139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4466695330037221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.684189845898545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.656429580683095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9673138394738158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6972223232620758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6935229915288865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6228794408082067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.032591198492079254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5203973366427483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7940565522080517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7249703376728119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10128728509869178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1910170315914288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38703352237972943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3896771204701395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6604250426023326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34236723707357686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9742627379342439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1702824941049863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16713156969638787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9880771660719518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13032127286669581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2635709100365176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8379306664459552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11121612773667083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38024798453754344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1589327273470467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0407794124115903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2775000761433677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11419202610302892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2342232663626299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5994137228310898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.80636127737939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6193014445560537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6228794408082067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16713156969638787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5203973366427483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13032127286669581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.396055255555313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.029847886427386658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9795966918463286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5589482772910871, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7772147089364763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6604250426023326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5577466742427416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7102719740069302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49341142479427, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1702824941049863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.032591198492079254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.056014653495108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.712195021450221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2635709100365176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10128728509869178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1910170315914288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38703352237972943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26003747713268616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34124517474787686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34236723707357686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6935229915288865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010941378681257607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.509968674609927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.032591198492079254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.715403171639958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.056014653495108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4182179405400331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2635709100365176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10128728509869178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1910170315914288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6472368935702844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2504230987628195, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6604250426023326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5994137228310898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6935229915288865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3409108185860785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.032591198492079254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15099875918716044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7940565522080517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7249703376728119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10128728509869178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18105616589182966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.692001544780186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20497106438648083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6604250426023326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34236723707357686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6935229915288865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6078966268764473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1702824941049863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4880361193702392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5203973366427483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13032127286669581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4887874098210314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10128728509869178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1910170315914288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38703352237972943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2800094233199615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26003747713268616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6604250426023326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6292428456712416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6935229915288865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1702824941049863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0377672302947536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16713156969638787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44447001822706406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.056014653495108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13032127286669581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9185408538823134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10128728509869178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1910170315914288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6472368935702844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26003747713268616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2342232663626299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5994137228310898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6663392480889313, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5018478403967512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46592533567974304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6228794408082067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173264015009225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16713156969638787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8204978194138343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.086687932625264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7940565522080517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7249703376728119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6862439573516808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42106960575768687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5315805953998747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0243388485548481, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.271530722126201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3896771204701395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2342232663626299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34236723707357686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7402520057034442, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6795261368505083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0349578431902677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8160054831169877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2676147614438793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.389347450067163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6566148780637056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9454912809450271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.423776632781129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27822999057177117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.11272618460953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5467538004732091, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6795261368505083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0349578431902677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8160054831169877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6876989836361693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8712891676826315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6566148780637056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4678268673672854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.485070558552779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.423776632781129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27822999057177117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.11272618460953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.016492204673801, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6795261368505083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.1033191621763905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8160054831169877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2676147614438793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4170670527887728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.246912385049879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2623202057304452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.423776632781129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27822999057177117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9080907939348678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.11272618460953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5467538004732091, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6795261368505083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0349578431902677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8160054831169877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2676147614438793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.389347450067163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2892897720527554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6566148780637056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7750442646001418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5727529215230713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.423776632781129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6923909961651407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27822999057177117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.015713032558713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5467538004732091, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6795261368505083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8607689612980647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8698516772065843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8190233294677058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5840365421799032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.389347450067163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6566148780637056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9454912809450271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8782578160082766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27822999057177117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1437901477914774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09866167615442223, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6965399093964066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.226188407066981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8061677033404735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.83599013243597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2245738973927978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0483025980337917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26648184938741126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5797316129417664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1680912817324367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13435973851069166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.123492503078232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25512302395106456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1861655463216425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17226408607718513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.685938789508657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9667699519195403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6797088352309616, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6965399093964066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.226188407066981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2880171249285376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.83599013243597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.389347450067163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0790023018526393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26648184938741126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9096748272608768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.515084565159587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.123492503078232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7205719674681639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17226408607718513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.927649174605312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9667699519195403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6797088352309616, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.607788304372847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1765519659864614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1745325712027226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.83599013243597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7762174730684016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3675993622444869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1003976368443051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1618225595898059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.123492503078232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25908300690557595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7261094176734022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7205719674681639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.927649174605312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8882283225295089, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6795261368505083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3955228258690395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.851132181607191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7227958816567908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2676147614438793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7875165757612287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2897530604874714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6566148780637056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9454912809450271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.423776632781129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5244321029984029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.049249694987691106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.11272618460953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5467538004732091, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1003117889278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9240201358159532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0349578431902677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8160054831169877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2676147614438793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5034057827998031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.039685056002079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9454912809450271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0684952355203414, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4847208238284275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7171247007585562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37738691751334785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.485892431455313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.927649174605312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8122793066031471, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1882192029079284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.552790903349991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.257419298157075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.439466558038005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.204166615640416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29507711652461066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7299130850244576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.445563634976644, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8877829863949576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8976063419031233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9729821992944391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.498986988927657, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7387074846665351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.199953544073172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9885019851079564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2699846309470093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2677126270222476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30167964426077987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.856530224507462, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.424563739429879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9509288466854624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4858002600266333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20019435402549257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2095732996034637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7009807333337696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7200025231318206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28107716568798036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.452566506265702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2613496890557359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2836647326408688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.866162843445598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2681595786686184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4989403871934424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2861832353317957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34874213427102263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.029866605066430574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9951490978701927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28961964831014786, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4689871795631386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4182176944707825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.56719188463739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.035919770585013056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.35815609942575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6417013551932605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5579285892246557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9059877173571146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.247469937640509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9063366916256412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4444374620050944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0038335382848261323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.448878112607488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.498423145512486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6717744800647955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7855280359493846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2672718209442024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6168930476429064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7966300809976795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2793801753322143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17876957673180274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7902122917916332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4909533374204325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1629381582850686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34760692698283063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.568527437351307, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8657705341345956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4272506418661004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5781287155721928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.301399473519512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.637304557343646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8475556507285578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9813241218882337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13359079027587129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5296695826711922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.047582733549773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.471013608362484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5497149570458013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6964312055095726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35886754720551944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3701383160871447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.142757831755442, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.661173222062051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3584517901759505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45947242374165165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6123675893293705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.642236202782337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8967180716052108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06864189439623336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1057258093650155, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.557010965397864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10886334200010506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3447431175819173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8910254341080406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.642236202782337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1933022212174074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7193119137120143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29137382314664473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9341520890800554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0005715473966811935, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1809068387561923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5676058263638666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21328161990722866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.264507646438821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8910254341080406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32607974268814943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3418604201228876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7193119137120143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29137382314664473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9341520890800554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04497978025291838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0005715473966811935, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7340450682517679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5676058263638666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10886334200010506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5427768306493395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45947242374165165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6123675893293705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.642236202782337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8967180716052108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29137382314664473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1057258093650155, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5676058263638666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.008952669213253883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11695305289379743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8432379545220954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3813901633327395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.642236202782337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7193119137120143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06864189439623336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32198801715257896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1057258093650155, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5676058263638666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43461893317305655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10886334200010506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3114850718964275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7493226763632403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6385859614131394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.997233886298291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3284002214563384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26622716331474333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12788222121852177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9341520890800554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0005715473966811935, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.661173222062051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.497916198887272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3584517901759505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45947242374165165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6123675893293705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7058499085754172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8967180716052108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41633834282052956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4661205424948647, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.428543422060581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6251657550335663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2019084628203682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42122356060062915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6123675893293705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40687863195539975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.057458743272400636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5104453537606557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8967180716052108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06864189439623336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1057258093650155, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.824307605301108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.661173222062051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1250556475390905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.886281324631191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3584517901759505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45947242374165165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6123675893293705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3851687474530731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1022177729282836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3525934561674213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3191177626947037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12139234395553604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1057258093650155, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1761717676126064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5676058263638666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10886334200010506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36565450987537523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6635327058989735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8910254341080406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469413654737536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.642236202782337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9544590059240416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7193119137120143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29137382314664473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40351236611716124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0005715473966811935, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8537870476706315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2385203755741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.51155814235387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29756288191756997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4187359191580076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3431868656260946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5405557960902385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0770158407690285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1018153095738654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15784616316944355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2073617480189904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16717117118649272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5244954159665234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.948545524027716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7219960649920774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.460199994956648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5567179836435032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3020687507956126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3267298225220743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638529166100957, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8537870476706315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9073669794483726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.51155814235387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.060710473222876704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4187359191580076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3431868656260946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.545014033560526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6755365201628966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8220027820020013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15784616316944355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.898813810174909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16788155930957777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5244954159665234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.948545524027716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7219960649920774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.460199994956648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.023411313411379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3020687507956126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3267298225220743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9328853207497246, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8537870476706315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2385203755741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.51155814235387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16802407879850653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0882905931721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3431868656260946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5405557960902385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0770158407690285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1018153095738654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17058539055291194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.093782523273268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16717117118649272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8449510971974377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.948545524027716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7219960649920774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.460199994956648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5567179836435032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3020687507956126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8757102800328793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638529166100957, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8537870476706315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4895500060812799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530746827243428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29756288191756997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4187359191580076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3431868656260946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5405557960902385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0770158407690285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1018153095738654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15784616316944355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2073617480189904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16717117118649272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3322291603947005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.948545524027716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6379663569952336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.460199994956648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7609722758014021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6144725528864112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9407250608862947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6305557307565666, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9938063624262083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4408442549388981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.637203939250561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7572949612103221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04163906288059133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2304397807222296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3832505299459756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28246075495639256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40374394448512857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7724314130983854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08019140514225653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0797822900055477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7388673707981848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5316518211936024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.033917309230292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4331707001156525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2979882623090344, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9938063624262083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4408442549388981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.637203939250561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17173557527688033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34709169452331645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2304397807222296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3832505299459756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3069321201986994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40374394448512857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9890320740772902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08019140514225653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17417798683795832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5443555635058437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7388673707981848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.00923658074343836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.033917309230292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37226515739701527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2979882623090344, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9938063624262083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4408442549388981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.88167857461632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7572949612103221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34709169452331645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2304397807222296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36948851101506963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28246075495639256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40374394448512857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7724314130983854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1675639430174828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0797822900055477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5443555635058437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9608274992933128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.00923658074343836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.270595025378729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37226515739701527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2979882623090344, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9938063624262083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6304143783900005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.637203939250561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7572949612103221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04163906288059133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2304397807222296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47263485887396073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17144442907759377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26665270772466876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7724314130983854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08019140514225653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0797822900055477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9837094984029866, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7388673707981848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5316518211936024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.033917309230292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4331707001156525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9627213813283695, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.105981772426055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4408442549388981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.637203939250561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7572949612103221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34709169452331645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2304397807222296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24658140254368993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1771444385327237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0727714915805102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7724314130983854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6193492314026321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6770561854892836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3937090621460455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7388673707981848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.00923658074343836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8852023758806831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4331707001156525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2979882623090344, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9938063624262083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4408442549388981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8731122901653885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6110215254147552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09774550347796418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.99151848103894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3832505299459756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28246075495639256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3855831469184504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2249043534049826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08019140514225653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16574892199115698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7388673707981848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5316518211936024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9286852054270964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4331707001156525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2979882623090344, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2296912594196926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1070888282065963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8089754219065117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7499883461812058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16866837416160096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5510896176275789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.04141297876251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.073283677022507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3249547302152296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.971126795465073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.896108862841145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2897443703226139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9803874863982422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.72641901061591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4252780959253915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07582694002788509, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8665091549632287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4658715241699576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.704351363222401, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17121264120438762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1070888282065963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8089754219065117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7499883461812058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36766257284983506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5510896176275789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.04141297876251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.073283677022507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8696475453099781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6107844194626977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.896108862841145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2897443703226139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8950753906201452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4252780959253915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35311670180274807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8665091549632287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5185025809182358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.704351363222401, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15814375945122716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9277726311679557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.781451901400571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19447405932455553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21744326638280015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7903621764413769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3728014270263866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3787942802655015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8696475453099781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1429199797575862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.175739269590657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2069999061406173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7040754581613977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4271110067020916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07582694002788509, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5498081048007779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5185025809182358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.393875008064755, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24552156657074187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9277726311679557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9459734071055994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29876779617177257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21744326638280015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9728615141244596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1076402345413126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3787942802655015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8696475453099781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3732282235773563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5922995261449833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2069999061406173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.72641901061591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8592258214520725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07582694002788509, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5498081048007779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2031249806917241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.465206914010205, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17121264120438762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3186146345746232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.072227225536662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19447405932455553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21744326638280015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8228944296449298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.04141297876251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3787942802655015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8696475453099781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4905406989247454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9741031764097974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6537503167663927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7040754581613977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7208904847908975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21637372469082716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5498081048007779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5185025809182358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.9812429567672645, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008649388982385986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6112792733623635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.781451901400571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19447405932455553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46180269198159624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7903621764413769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1076402345413126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3787942802655015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8696475453099781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3732282235773563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.061039472939018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6607037932266897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.72641901061591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1963532552523222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07582694002788509, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8000002433616973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5185025809182358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.2393008893236885, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24552156657074187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9277726311679557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6874814972224357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41137220029272936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21744326638280015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7606244259934025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.04141297876251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3787942802655015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9935570231167431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36199430866596627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.061039472939018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2021977174035525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46844697444945743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.72641901061591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.953942774186295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.222503796948986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5498081048007779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5185025809182358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.9812429567672645, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7711661998208006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.056118118661981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.424563307552271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4305250641297236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30712578308400207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6463743019887993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8405025153365139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.318994779013041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.566017662787357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.922884285162352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41261418680697015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0409548243163893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.056118118661981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.369830416694604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4305250641297236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3593134128900216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8204317833086263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8405025153365139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.638962736882516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24372481371177845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.922884285162352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41261418680697015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0409548243163893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.056118118661981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.369830416694604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4079272414212626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8830648562684553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9729629935255573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7434225728986938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6463743019887993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8405025153365139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5293036243041478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.318994779013041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.566017662787357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5347369848224464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3604240073938164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0409548243163893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41638740668779006, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9919573783771594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23653179493654616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.056118118661981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.822688805218253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4305250641297236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05884892315660545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7912422503278913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6463743019887993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4514141787197061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5075199823573056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.318994779013041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.566017662787357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.922884285162352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41261418680697015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0409548243163893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2321103995072467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5320845212435985, enabled: true}
species:
  - id: 0
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10002, 10003, 10004, 10005, 10006, 10007, 10008]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.25294145607191854, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8457154780073106, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.27817182352448255, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9362721589418697, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1168957883238686, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0871818651913894, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.333307222912201, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8990777514816972, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8822102245556886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.365346250126425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0794528409726736, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.335888449080089, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.36968231013760045, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.38226907132566784, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6256378904786306, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2301461310731705, enabled: true}
  - id: 115
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 72
    members: [10009, 10010, 10011, 10012, 10013]
    representative:
      id: 9913
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9770065468216845, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.37351472814460224, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6974847379717978, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0970102084032034, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.4239551637191776, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2313660015715515, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.774890604148665, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.0949767032562345, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6230472941948504, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.06264224008056232, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8390971266789993, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.060569719962997, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3016492184976586, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15905411435226224, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.617767250555574, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5960899477527468, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8380004235363689, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7548195669482551, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7353201640891922, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.312205395615098, enabled: true}
  - id: 133
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 84
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.647618087310291, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.867352473373618, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7915776085396093, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09809416151898814, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.015479368487656, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0913062784881886, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8346057774222111, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.40428571837286703, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9245502956871041, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1458669619630057, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.9361938648623116, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.169975631408287, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.803306824312831, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5170701623013751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.5137962775393254, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4511343950803441, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.05552763213685715, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.1759351734921286, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6052269482775272, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.74473756806142, enabled: true}
  - id: 134
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 84
    members: [10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10096, 10097, 10098, 10099]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8821028082765572, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1837241129490619, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.631493115348636, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2255068202051415, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4957365907680793, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3808070619424011, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.649430849722812, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2316270825558593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9230312085323329, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.04695520961066857, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7676704583585883, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8678676294351289, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6842530767118165, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0282708410636627, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.076261716293784, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7340567817013018, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4006707723917897, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5791577464903497, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9695861290141061, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9770561623943752, enabled: true}
  - id: 137
    best_fitness: 1.6898265817498626
    last_improved: 85
    created: 85
    members: [10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6935229915288865, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.15892731278568673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4373638299876728, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.184248816770959, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.032591198492079254, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.012357358724537026, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.47567370569362794, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.482527906806618, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.48439542307699, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.10922365062023853, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.033522021058954965, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1935860965574894, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6514131859069308, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.011930749539550423, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.16367095664054193, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3896771204701395, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.26166036829633277, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.34236723707357686, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4011685154676954, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.32613259475457357, enabled: true}
  - id: 139
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 85
    members: [10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6965399093964066, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8452910269227154, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.8972504937653314, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1745325712027226, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.83599013243597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9901974898385624, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8149385621486435, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6566148780637056, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6637762076298406, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6145050540282894, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3123685274084511, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.123492503078232, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0889042362487287, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7878028037864584, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.23974605678954197, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0921414474492375, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8343539167939817, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.11272618460953, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.24838125870613, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6797088352309616, enabled: true}
  - id: 140
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 87
    members: [10056, 10057, 10058, 10059, 10060, 10061, 10063, 10064, 10065, 10066, 10067, 10068]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.1070888282065963, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0919990716945494, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.066553756611276, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4939405463238318, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2093855604935151, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.3650376817163297, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9873841547029938, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.180946523772354, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.45823466340367297, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9803874863982422, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8289599941005845, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0488393072621058, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.35179937014921947, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -5.2393008893236885, enabled: true}
  - id: 141
    best_fitness: 1.6898265817498626
    last_improved: 89
    created: 88
    members: [10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078]
    representative:
      id: 9975
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.38106795221471, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.661173222062051, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4277826041761157, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2898819075760022, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.17865213231481913, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.39732410944000823, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.2546300782436033, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.45947242374165165, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.6123675893293705, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9841368380544984, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.10245203509886769, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3897234246378265, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7576965142497143, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.9016693841281753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.6228396773207683, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8967180716052108, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.06864189439623336, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.22534310731213614, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.14585292106353756, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.117746513519545, enabled: true}
  - id: 144
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 91
    members: [10079, 10080, 10081, 10082]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.49151654757355256, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2385203755741674, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.51155814235387, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0377253299689049, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.744119723989993, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5925655307460787, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.5405557960902385, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0770158407690285, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.781784015848389, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6523794674950751, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.2073617480189904, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.0865230266786573, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.5244954159665234, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5605972709905865, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.7219960649920774, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0654841062735145, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.7578120851161865, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3020687507956126, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3267298225220743, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7638529166100957, enabled: true}
  - id: 147
    best_fitness: 0.8802488794606643
    last_improved: 98
    created: 94
    members: [10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9938063624262083, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4408442549388981, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.637203939250561, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4042286566011317, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7572949612103221, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.04163906288059133, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2304397807222296, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3832505299459756, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.28246075495639256, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8639465624629864, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.40374394448512857, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7724314130983854, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.08019140514225653, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.0797822900055477, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.4519263114499115, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7388673707981848, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5316518211936024, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -4.033917309230292, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4331707001156525, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2979882623090344, enabled: true}
  - id: 149
    best_fitness: 1.6898265817498626
    last_improved: 96
    created: 94
    members: [10089, 10090, 10091, 10092, 10093, 10094, 10095]
    representative:
      id: 9994
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24552156657074187, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.9277726311679557, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.781451901400571, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5206297376131517, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4365207313043518, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7903621764413769, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.04141297876251, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.247496705445299, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8696475453099781, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3732282235773563, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.061039472939018, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4354362865192014, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2069999061406173, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0921108973485951, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.72641901061591, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4271110067020916, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.07582694002788509, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6942535878728777, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8870533498081719, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -5.805132167190847, enabled: true}
  - id: 152
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.40445068105396553, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5211344255761423, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0058131295639714, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.8490790404888524, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.010435058741986136, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6297293435881213, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.34772680253255545, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4748405334308584, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5161357037003476, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1337259334792114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0816941555986465, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6942372617579187, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.228554869916405, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.249221202510363, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9067216720897981, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8836965428832735, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.531480940899766, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4210967271294988, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0526252372311045, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0667435746881757, enabled: true}
  - id: 153
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10062]
    representative:
      id: 10062
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9074433838018037, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.670754594086806, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.2836647326408688, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.866162843445598, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2681595786686184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9685100685933639, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.975984708418897, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5163663555197293, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2733957578225832, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.4989403871934424, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.07528457293874402, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2861832353317957, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.34874213427102263, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9536926259721826, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6076499500867563, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4124369239330137, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.029866605066430574, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.007252668056745, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9951490978701927, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.28961964831014786, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 1
  genome:
    id: 156
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8442211003520548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4885288148834405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6000766561293673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9308293923506301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5170305952954151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4465446707383325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4252878383010308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9528647969331969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7390358164415065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3601288709062853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6781311959102074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9762728112348242, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4889798083482786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880728359953483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49506119075593824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43484894634196064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28581616458371206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.903576484521186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7151113314970459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12364405382393051, enabled: true}
history:
  - [0, 1.0220811743112028, 0.039836543171865385, 0.16639777405163847, 0, 75, 3, 6, 20, 0]
  - [1, 1.6898265817498626, 0.12373138131600324, 0.2786583442952871, 0, 156, 4, 6, 20, 0]
  - [2, 1.6898265817498626, 0.3394233977237818, 0.2737043937970118, 0, 226, 5, 6, 20, 0]
  - [3, 1.6898265817498626, 0.363790308875336, 0.38861695297820514, 0, 300, 7, 6, 20, 0]
  - [4, 1.6898265817498626, 0.6403064235245288, 0.5628751197547284, 0, 400, 5, 6, 20, 0]
  - [5, 1.6898265817498626, 0.7427926595069951, 0.5628106972952784, 0, 500, 7, 6, 20, 0]
  - [6, 1.6898265817498626, 0.7678084694646553, 0.5747754023288405, 0, 600, 6, 6, 20, 0]
  - [7, 1.6898265817498626, 0.6395263422831963, 0.49193351612267894, 0, 700, 5, 6, 20, 0]
  - [8, 1.6898265817498626, 0.6685382216778859, 0.5312495084026051, 0, 800, 5, 6, 20, 0]
  - [9, 1.6898265817498626, 0.7161345622786484, 0.5444333211113196, 0, 900, 7, 6, 20, 0]
  - [10, 1.6898265817498626, 0.7567105043972311, 0.5863441648725567, 0, 1006, 7, 6, 20, 0]
  - [11, 1.6898265817498626, 0.7198859905868816, 0.5639870857515188, 0, 1100, 7, 6, 20, 0]
  - [12, 1.6898265817498626, 0.655777673186159, 0.5826214838706503, 0, 1200, 10, 6, 20, 0]
  - [13, 1.6898265817498626, 0.7214312741003341, 0.5666313684317461, 0, 1300, 11, 6, 20, 0]
  - [14, 1.6898265817498626, 0.7283259957285699, 0.5779550440613999, 0, 1400, 7, 6, 20, 0]
  - [15, 1.6898265817498626, 0.5998410275335434, 0.5120599808157109, 0, 1500, 9, 6, 20, 0]
  - [16, 1.6898265817498626, 0.657134803955646, 0.5659639617114695, 0, 1600, 10, 6, 20, 0]
  - [17, 1.6898265817498626, 0.7169600879499589, 0.5886089297480701, 0, 1700, 9, 6, 20, 0]
  - [18, 1.6898265817498626, 0.6692845049884061, 0.5622492174289823, 0, 1800, 11, 6, 20, 0]
  - [19, 1.6898265817498626, 0.6324042046330902, 0.6038218251748055, 0, 1900, 12, 6, 20, 0]
  - [20, 1.6898265817498626, 0.6327506765676864, 0.5719586328456467, 0, 2000, 7, 6, 20, 0]
  - [21, 1.6898265817498626, 0.5412487018616063, 0.5502005677485803, 0, 2100, 6, 6, 20, 0]
  - [22, 1.6898265817498626, 0.6862789327320225, 0.5380659446649585, 0, 2200, 8, 6, 20, 0]
  - [23, 1.6898265817498626, 0.5358111148168446, 0.4773413422033229, 0, 2300, 6, 6, 20, 0]
  - [24, 1.6898265817498626, 0.4682351387090087, 0.5021062811331591, 0, 2400, 9, 6, 20, 0]
  - [25, 1.6898265817498626, 0.6734451416533946, 0.5783782762514522, 0, 2500, 9, 6, 20, 0]
  - [26, 1.6898265817498626, 0.5574595947128586, 0.5449621522504018, 0, 2600, 8, 6, 20, 0]
  - [27, 1.6898265817498626, 0.6670731337109302, 0.563153991360551, 0, 2700, 10, 6, 20, 0]
  - [28, 1.6898265817498626, 0.801782410731028, 0.5973288572252011, 0, 2800, 12, 6, 20, 0]
  - [29, 1.6898265817498626, 0.7796933702260425, 0.6249439054864155, 0, 2900, 13, 6, 20, 0]
  - [30, 1.6898265817498626, 0.6523051811228985, 0.608899912053112, 0, 3004, 13, 6, 20, 0]
  - [31, 1.6898265817498626, 0.724979427022146, 0.6401470933666993, 0, 3101, 13, 6, 20, 0]
  - [32, 1.6898265817498626, 0.7448392257518472, 0.6200478934113108, 0, 3200, 13, 6, 20, 0]
  - [33, 1.6898265817498626, 0.7390736746532158, 0.6481749638005332, 0, 3300, 12, 6, 20, 0]
  - [34, 1.6898265817498626, 0.7365113183959942, 0.6335818253107002, 0, 3400, 12, 6, 20, 0]
  - [35, 1.6898265817498626, 0.631169541785143, 0.6432726163339622, 0, 3500, 11, 6, 20, 0]
  - [36, 1.6898265817498626, 0.7819051061006971, 0.6722996629624234, 0, 3600, 11, 6, 20, 0]
  - [37, 1.6898265817498626, 0.7316167554859969, 0.618493064400718, 0, 3702, 12, 6, 20, 0]
  - [38, 1.6898265817498626, 0.7383656392074467, 0.5920132653643588, 0, 3800, 14, 6, 20, 0]
  - [39, 1.6898265817498626, 0.7068206615626454, 0.6409866179261876, 0, 3900, 13, 6, 20, 0]
  - [40, 1.6898265817498626, 0.6049209448781806, 0.6078705007593467, 0, 4006, 13, 6, 20, 0]
  - [41, 1.6898265817498626, 0.7042147269909447, 0.6082327164782049, 0, 4100, 15, 6, 20, 0]
  - [42, 1.6898265817498626, 0.7236905108208903, 0.6295816714454383, 0, 4200, 13, 6, 20, 0]
  - [43, 1.6898265817498626, 0.6393553678963528, 0.5510464320198817, 0, 4300, 11, 6, 20, 0]
  - [44, 1.6898265817498626, 0.7073453339926522, 0.5640049096943299, 0, 4400, 9, 6, 20, 0]
  - [45, 1.6898265817498626, 0.5969418958061494, 0.5327170984019228, 0, 4500, 9, 6, 20, 0]
  - [46, 1.6898265817498626, 0.743851971126169, 0.5998845802768787, 0, 4600, 11, 6, 20, 0]
  - [47, 1.6898265817498626, 0.752740896518064, 0.5666721926834847, 0, 4700, 12, 6, 20, 0]
  - [48, 1.6898265817498626, 0.731076838607776, 0.5186513211036228, 0, 4800, 12, 6, 20, 0]
  - [49, 1.6898265817498626, 0.7445414182580068, 0.5855198146610101, 0, 4900, 10, 6, 20, 0]
  - [50, 1.6898265817498626, 0.7370179659530615, 0.630704142655256, 0, 5000, 10, 6, 20, 0]
  - [51, 1.6898265817498626, 0.7714118124596091, 0.5853519807779781, 0, 5100, 9, 6, 20, 0]
  - [52, 1.6898265817498626, 0.6884970119573759, 0.5507404437886226, 0, 5200, 8, 6, 20, 0]
  - [53, 1.6898265817498626, 0.739001707104594, 0.5313977023057754, 0, 5300, 7, 6, 20, 0]
  - [54, 1.6898265817498626, 0.6318212846289558, 0.5616621280682973, 0, 5400, 7, 6, 20, 0]
  - [55, 1.6898265817498626, 0.6883874400374325, 0.5498628882313124, 0, 5500, 8, 6, 20, 0]
  - [56, 1.6898265817498626, 0.6948742064906558, 0.5743938986699831, 0, 5600, 11, 6, 20, 0]
  - [57, 1.6898265817498626, 0.7101075504629268, 0.5189498736844014, 0, 5700, 10, 6, 20, 0]
  - [58, 1.6898265817498626, 0.6487820113627977, 0.5294585168615868, 0, 5800, 12, 6, 20, 0]
  - [59, 1.6898265817498626, 0.6921070787001699, 0.6016529071228888, 0, 5900, 10, 6, 20, 0]
  - [60, 1.6898265817498626, 0.6871444755653943, 0.5501338186302767, 0, 6001, 12, 6, 20, 0]
  - [61, 1.6898265817498626, 0.6213741620419981, 0.5605751901977489, 0, 6100, 10, 6, 20, 0]
  - [62, 1.6898265817498626, 0.6900504502593006, 0.5984522828427966, 0, 6200, 10, 6, 20, 0]
  - [63, 1.6898265817498626, 0.6715447311264704, 0.5443909426247695, 0, 6300, 7, 6, 20, 0]
  - [64, 1.6898265817498626, 0.5992302457282019, 0.5729001394756239, 0, 6400, 6, 6, 20, 0]
  - [65, 1.6898265817498626, 0.655469158146797, 0.5173052085724039, 0, 6500, 9, 6, 20, 0]
  - [66, 1.6898265817498626, 0.6342292763313309, 0.5555275417805768, 0, 6600, 7, 6, 20, 0]
  - [67, 1.6898265817498626, 0.61897169740503, 0.5121373423923115, 0, 6700, 9, 6, 20, 0]
  - [68, 1.6898265817498626, 0.626083193725701, 0.5011806073623525, 0, 6800, 10, 6, 20.01, 0.01]
  - [69, 1.6898265817498626, 0.6719457119966458, 0.5180398860578257, 0, 6900, 10, 6, 20, 0]
  - [70, 1.6898265817498626, 0.6882261011530459, 0.5580599343033554, 0, 7000, 11, 6, 20, 0]
  - [71, 1.6898265817498626, 0.655704182199698, 0.5337391195440636, 0, 7100, 8, 6, 20, 0]
  - [72, 1.6898265817498626, 0.6559695359988622, 0.5909230488122602, 0, 7200, 12, 6, 20, 0]
  - [73, 1.6898265817498626, 0.6372917665451818, 0.5761291821980038, 0, 7300, 12, 6, 20, 0]
  - [74, 1.6898265817498626, 0.6823966966065633, 0.572662531217857, 0, 7400, 10, 6, 20, 0]
  - [75, 1.6898265817498626, 0.7001754040449363, 0.5297542274717896, 0, 7500, 10, 6, 20, 0]
  - [76, 1.6898265817498626, 0.7103720207896979, 0.561167160449727, 0, 7600, 12, 6, 20, 0]
  - [77, 1.6898265817498626, 0.7823635390563457, 0.6030421886716459, 0, 7700, 11, 6, 20, 0]
  - [78, 1.6898265817498626, 0.6265823886840576, 0.5648981531032757, 0, 7800, 12, 6, 20, 0]
  - [79, 1.6898265817498626, 0.7738281942272957, 0.5247485884727552, 0, 7900, 9, 6, 20, 0]
  - [80, 1.6898265817498626, 0.6353090269680015, 0.5141729535037859, 0, 8000, 10, 6, 20, 0]
  - [81, 1.6898265817498626, 0.7306432498229085, 0.559347853557991, 0, 8100, 10, 6, 20, 0]
  - [82, 1.6898265817498626, 0.6963819117044022, 0.5564702300265044, 0, 8200, 8, 6, 20, 0]
  - [83, 1.6898265817498626, 0.662710764825513, 0.5943790398528109, 0, 8300, 10, 6, 20, 0]
  - [84, 1.6898265817498626, 0.6771216554437602, 0.5739690786955877, 0, 8400, 13, 6, 20, 0]
  - [85, 1.6898265817498626, 0.705371058471043, 0.5526000547464831, 0, 8500, 15, 6, 20, 0]
  - [86, 1.6898265817498626, 0.6079844125356191, 0.5037185920150353, 0, 8600, 13, 6, 20.01, 0.01]
  - [87, 1.6898265817498626, 0.7630780764433379, 0.5506943781997553, 0, 8700, 12, 6, 20, 0]
  - [88, 1.6898265817498626, 0.720752374945115, 0.5728547623085318, 0, 8800, 14, 6, 20, 0]
  - [89, 1.6898265817498626, 0.7441049741335644, 0.5666556020337417, 0, 8900, 12, 6, 20, 0]
  - [90, 1.6898265817498626, 0.6735346115979287, 0.5710329802099636, 0, 9000, 12, 6, 20, 0]
  - [91, 1.6898265817498626, 0.73232054430556, 0.541260590576867, 0, 9100, 13, 6, 20, 0]
  - [92, 1.6898265817498626, 0.7610659133213047, 0.5962697407507975, 0, 9200, 14, 6, 20, 0]
  - [93, 1.6898265817498626, 0.6851003335119912, 0.5944065722416234, 0, 9300, 12, 6, 20, 0]
  - [94, 1.6898265817498626, 0.7808367820040226, 0.6126964017073858, 0, 9400, 15, 6, 20, 0]
  - [95, 1.6898265817498626, 0.7132647788884383, 0.5531329750142883, 0, 9500, 14, 6, 20, 0]
  - [96, 1.6898265817498626, 0.7740428872395083, 0.6050976415668695, 0, 9600, 13, 6, 20.01, 0.01]
  - [97, 1.6898265817498626, 0.7442111229109061, 0.589607681499085, 0, 9700, 11, 6, 20, 0]
  - [98, 1.6898265817498626, 0.7721924247214592, 0.5592484763885132, 0, 9800, 11, 6, 20, 0]
  - [99, 1.6898265817498626, 0.6780274786325589, 0.6021349221696505, 0, 9900, 12, 6, 20, 0]
# checksum 14bdc7a3b90ce9fe
