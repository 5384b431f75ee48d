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

rng: 5511124197281522166 1694287730444420597 1975648842246380217 5478684963597712182 7665915078507415298 7692928116565729304 2481488680310821784 7694698409946349036 4565778633273086721 7276830782574910001 4770265192592373668 6435874093075780872 15760337325810113322 2422495126548112061 3623175573510127519 11332848081991846756 10951199665558072083 12577221441761446189 740113900044836303 5609799430039566640 11147176307993837936 6889055598553292313 8535640933674792139 10418607521982992706 9325602727374006212 14817800985962779950 11173097959444582146 13327409643880342027 13348988750311299880 7446850724636659838 7512633145828163875 8769316732904583285 876538947940596892 1267549788367834664 9230079566316339095 17393471757886253414 8303225235530274525 1395068105298398105 12104282469938085081 12121704689818460432 6768247152028759967 14270525790441115625 6727952205665756281 2358195807903323652 4270895198194172487 8612353288563961219 12488699545116948000 4525725710810370103 11560380636528789133 5768740534258058410 6634100071775189987 2275169649247517729 8785299446756845017 15008278414261175025 12796734896310145477 13613113884606287505 13513210576559173910 17430439132593815296 12628643062578042583 16548630728396665526 12482930824884976093 6058488160577196704 14290824674208925260 17860720396730374847 16180771720607162242 14864831572767983497 3238111643358102589 934657005205214950 13428691978146031975 17351184904711706327 11539484849830798430 12417940352211715525 2309312298127264994 1996256255005913726 16548675749778918503 7473485108847682649 3963814763465916297 4607616622154089863 13583189191052346081 4792767884806527098 13157930158663955445 12872434410916516940 5718132443228496382 8004031603683358119 10823416936236110548 7656604773722635209 6762668514661914600 2753670381125371866 12902416593472615307 9043307932947291359 6847017537461050986 18419468306538188309 9656661886681060603 17665649275662808880 15173416785284105029 12099403439492028623 25134177348881998 9519765238921647590 1746189577401059592 14801998386692590859 9342222034076247947 11317510748986135371 14193953922949124470 12073761470280932671 5778245374443898200 9507422996980081860 11704703157500014664 5996493117318947079 5813660958234770900 10240709128670017888 10490082673026432916 13878988668027379627 3664846035284160635 2879947899973356346 17067797356177383772 12939004553695242283 13200576363346049835 3823854061997445032 17409948299185547502 3922554230957200345 10267178551715906580 5016078027276828024 14367220347772778360 1574922920720164287 3150818405840690663 7258530582969961307 12595201837369721276 7228580511566631146 16777469488102706708 11622120621886217368 11351847185358882876 3977277157101555394 11570956124885706150 5685886299218978562 1822925690902205535 3103983753115831443 8811127490437908420 2668764199030687634 11273364141537501127 1693059866830043205 12821103178392655603 9085865894312874217 16769428406349046452 15899169434420931738 15057218519029834963 4762251017240103924 5034583495140984477 6116206829535117763 10367333600700867115 8911003668590789788 16451562902564773539 5769243278345715780 6274009036931485441 14966542267104922934 18409994684571693169 14556714578477385272 12774893474970876002 14162090166205721748 16084482501862265331 9089828459835285809 2159608814370210550 4059010199184272925 5476531696113480114 18367630001132276753 10229020695149981850 14124530651582243523 2477643244169258630 2756292632843191399 668828431588892979 3788507297437688696 16516438138452567836 15343316921653579742 3816660771072343648 10324929651690816104 5789826808064762204 3728786598474026385 14165029271730848461 17411660100790562208 15664710482777698145 7634465993064003273 14640429045218013188 7245579531205783960 15312674375806399897 462051220134784338 16335199953722626391 11163853491642854235 7419109324811615276 16389061879410719245 17206723029622316858 16826316102295174724 13994495255847899674 12750872029514495939 2702535019933934322 15640814531756888471 15025755179612881878 3244336721593443722 15483410935023580117 3681595647276311766 17538121228504895144 12900173851417657191 6474220858873123182 17866975629294808964 17339913924260801689 4256194421603755945 16789329166579354360 10558593822663121611 7776129026720189197 15304578273651948366 15646779758490104411 9230882456936167156 9013792528514033377 6770881156586257826 9192675836792980450 1791361339905527129 6319943795394008456 10072579301060543990 18166265503160682516 6788428830000686021 16703061846832536089 13820834084760963189 3480008802898245626 28382595737957837 10175580640017661792 22068982987407585 17222474703722179383 566179815838255027 2920861138786707052 10189653966890065341 17274813723957717412 15212283082337179104 9248564808566540865 8188963831252654337 12124682554895143462 2992378036478267106 8812828132552843306 813024625064469724 4861622658646560103 5949965282193622324 18173148422975904852 13708508829970218627 3643872359918071551 3877022990025843223 9700528167247070215 10313518036923823192 17076301850340453304 12946834835050881633 8730449370805183777 11383604036257213474 12133380381826099270 8381536682715206968 3566422223969441678 15565856158654115229 3117738824401815355 16379760045359192173 15832796224092928538 3083608433393987510 7002032446550888121 6410747807628646729 15544504618537738424 11850657052995688621 14877163341334862721 534000460190401084 3751175012661378127 16185115126661844074 16965244294103005703 5851581749623470741 11758961431259196197 9313601859277600546 3906545315849051498 8889949343834762296 17352038203382597949 6307070319426109821 4938492857037563529 1654605158688758782 16296681681147043375 7564073175743498100 14073551292896875493 4525665797642747987 2096756718925449836 310963977800253040 12162922165055594607 9157034476715256247 8461662688662534722 11082581389650122113 4004901257464789578 5642813895440148448 9363431614205800843 17559258653931757508 6198364918296507513 8688173990503708182 2749297283803645146 5866203266051058478 7031810110760701612 2620641822383456616 17276951314948908835 11323203050043023014 4628820765401077452 1972181104082088479 8155593117729941440 6107287648630183522 12770611765927364036 11086033874524337058 5318921819838229577 15456356519386495999 6328583446597949268 4376597506798257402 8733844270579648160 15342968246285666434 8209883078064661478 7637943123238764334 10836889420491542108 11891730530261415619 114
next_genome_id: 10000
next_species_id: 114
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [0, 12, 26], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23], [11, 5, 25], [12, 7, 27], [13, 8, 29]]
  splits: [[0, 5, 11], [0, 7, 12], [0, 8, 13], [1, 5, 10], [2, 5, 9]]
genomes:
  - id: 9900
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
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2296811018775098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43130004790469023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.791729018549398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09576330040807352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36099774698467807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.772444271987795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4829964433251397, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9085597540789285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.724616785116002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9659356472558649, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4140065394522091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9319802162097133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478899773653633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43130004790469023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6079894175895427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2858665324181078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7582706236248931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.010581473558616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.178064560044784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.596798658363671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9085597540789285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5524839144743945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581103617079699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3084569954043035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8344780884681764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4196697767458042, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2296811018775098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478899773653633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43130004790469023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2547368025415202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1470328705627377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7582706236248931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0086273891680824, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9659356472558649, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 9904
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
      - {innovation: 2, source: 2, target: 5, weight: -0.43130004790469023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.639147397301559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0161098828398933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2858665324181078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33582252210288577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.010581473558616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1333643472763466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1647484065697578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20827669137384644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.113526562953631, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2719135384896223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6248227022115225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7874663991068638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8330036884834852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0848093132953858, enabled: true}
  - id: 9905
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
      - {innovation: 2, source: 2, target: 5, weight: -0.43130004790469023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6843340711901262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.639147397301559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20247776244818616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.991939366960626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8867930125079246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.010581473558616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.87855850984924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7547827597885892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5207658865333032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1613415673294285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6248227022115225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7874663991068638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8880361466596486, enabled: true}
  - id: 9906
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7433516127306365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0775843638731713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.197778254396636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23262007968888687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8867930125079246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8895035070865993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7585791119037011, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.249150081619375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1028788359395612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 9907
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36964238127329097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.567648110289493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2547368025415202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9599602976987716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31787017271802886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.010581473558616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1163452455330152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1647484065697578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9085597540789285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1664868032231963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6248227022115225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03282573421342838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1679041254777807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06323357502121807, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6176780724791437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4980583728877491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3756971484539733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.639147397301559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0161098828398933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8715819334637906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7427683485583871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.543354229808916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.010581473558616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1333643472763466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5003469139888885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30520133488534207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2836258386490331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1664868032231963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6248227022115225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7874663991068638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8330036884834852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8880361466596486, enabled: true}
  - id: 9909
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2296811018775098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478899773653633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4509651267310619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.587574176832554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2547368025415202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2858665324181078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29099203056827205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7694477125536898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35446165712126954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.010581473558616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1163452455330152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9085597540789285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1664868032231963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9659356472558649, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8197867838802219, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1679041254777807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5903664502936748, enabled: true}
  - id: 9910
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
      - {innovation: 1, source: 1, target: 5, weight: 0.4259638739498649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9429228260602993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4336040318833327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015258579293558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2858665324181078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8867930125079246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.455779977500786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.183267125875795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7874663991068638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0275170959756796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8880361466596486, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5241150504446175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585293508444982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22726298774936898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7154131777069399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.026427033197597427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.829049358998426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2214604973820409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0010165609373711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1664868032231963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4209517110022165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47737893980178303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 9912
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
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1150134994814487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9127573987267594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2111814584939358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2521471390774648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5792853524323123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.978078849422302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.996326076646128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15890623651136027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6616331665831175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1977510989318747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2811268404705003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1815772567380423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4714449688496083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06997087654680767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3921249741011537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40736937141188695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.430218312470144, enabled: true}
  - id: 9914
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
      - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.099497597065518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4063360448802596, enabled: true}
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
      - {innovation: 15, source: 0, target: 8, weight: 0.8021561420506746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0223014499440915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.579643433011021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45949774453492304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 9915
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
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7265041092013871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.173680903622291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2111814584939358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2521471390774648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5792853524323123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.978078849422302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6529394893696634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6616331665831175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1977510989318747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9109675076425289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.787846644878667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8252969258333365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11253889712250276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3921249741011537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40736937141188695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32603434909938644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4076924006355276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5995948370152075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11934270668854113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.446260929181389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6538583405021062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9932154979701818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6616331665831175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6462020092181024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.25567506235606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.661274242010534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9500677255506685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36209326659439717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0223014499440915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.635838373040233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25042400604714965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 9918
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
      - {innovation: 0, source: 0, target: 5, weight: -0.32603434909938644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.099497597065518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.587857607367309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45050961391880506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5488571559690367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9932154979701818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1831731168230748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2683724320561525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.25567506235606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9784670357793077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9500677255506685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36209326659439717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0223014499440915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.635838373040233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22294094879585524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 9919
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
  - id: 9920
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
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717409853417598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.308332907688809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7145867300213866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30338596026981035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4367125433668785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7904367764496083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24485923471492627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0782131779169148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6605955178086506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12211676182692943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0646313653798005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717409853417598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.489413499726322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 9922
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
      - {innovation: 0, source: 0, target: 5, weight: -2.4529948597190585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4367125433668785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24485923471492627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5869922895506241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8098012383695803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6013256284503617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2556642580075495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717409853417598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.313851364019964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 9923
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
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05634427660763475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6013256284503617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7773276528003363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13912979320208102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9054583718094413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7202617436541037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 9924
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
      - {innovation: 3, source: 3, target: 5, weight: 1.224133536195743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5465122033133867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2380627824140862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7509995402451304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31970777463993216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8755875707665803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31752886486596116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9098062304562426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 9925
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
  - id: 9926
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2654380134702445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.542042467058497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24485923471492627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3299807383800044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.189043816825762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8121415689907674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5250216842865769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7681112464197446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19554045713056933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26906548300484334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8125097707471423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3432881042558955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8117284499489898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9098062304562426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17115376549461558, enabled: true}
  - id: 9927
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
      - {innovation: 1, source: 1, target: 5, weight: -0.4081641737945161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9987449890042839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41514901962905837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330032864966138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3837004707515502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4113715767503092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9981532162967579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1489156281051004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8079411686868458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6013256284503617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5990067587100736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6868145661867022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1043389015787752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9783322583021685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9098062304562426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.41806422585793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 9928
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
  - id: 9929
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
      - {innovation: 0, source: 0, target: 5, weight: -2.209732552448086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8769049141569912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4907594390446377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4691378699575059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2068035321720294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5567712759885415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40245951331509655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4587670325552715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17613992527522146, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39169968205515376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 9930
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
  - id: 9931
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
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3905918894348993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.371935317896767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1541624843026325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08059127642764496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0361510100632456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 9932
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
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.545795765183966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.085042777542413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1541624843026325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6923092715733175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8091429844623705, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4390809666118627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6623519446861501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5742746414917569, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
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
      - {innovation: 2, source: 2, target: 5, weight: -0.5002187109365901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5221934696162482, enabled: true}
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
      - {innovation: 15, source: 0, target: 8, weight: 0.9064116175879904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3018009110613469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09060222607713131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3454917446273995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4689245874483318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07075616574980076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20885142880066998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18266081061625628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3171576603591265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7426163659147986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8712687773085706, enabled: true}
  - id: 9935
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
      - {innovation: 0, source: 0, target: 5, weight: -2.0294345550729935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5639033084958424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4939625430802996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30702587675514853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7426163659147986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 9936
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
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5423020274834833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.999953473203913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0395154421104211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3739221018247445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5988669745490043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9996971464173038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318256281575033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19805013113341863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3955734986300055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2705960402373144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1541624843026325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26724078822425107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8033070749599607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6177165903686858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5685300228766069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15068791759950828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.437457690357951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.534004671212983, enabled: true}
  - id: 9939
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
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0767601466036054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8466095198701937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20167733605742288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6001722461398216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31216141519681573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5367168234023578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0702929548132656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.960093186072922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2541983890773163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11735896139567148, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.208959008543202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5336123452030956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32519329564697075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6001722461398216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1106987573426785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.021796371319236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3210172711514057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4045995017551274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.960093186072922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8861046272706066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6144792993763066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.208959008543202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5336123452030956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1447180694868313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6001722461398216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.885548691861262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4170106205000372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0702929548132656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.960093186072922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.165901697229484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6861793843671173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 9943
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
      - {innovation: 7, source: 2, target: 6, weight: 0.05457397977288708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.336386274086915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6595559177054438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9945369027237347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7884776291763322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 9944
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9004104684528856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.042228251993058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28585597238860294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32756722820476236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.068814648778724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6151016752434693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8503611883285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30180794281649115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4451488151659826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8486299123060874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0020939557633883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4099106084591654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.29002462246478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6151016752434693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21216231131912552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7891200620950873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.045099925549387576, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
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
      - {innovation: 3, source: 3, target: 5, weight: -2.558285576833816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023483018203057426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06502556074224453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8265703033314034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8237922106418799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326042906368364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3443168594231841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1225365264327218, enabled: true}
  - id: 9947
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
      - {innovation: 0, source: 0, target: 5, weight: 1.208959008543202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3087824788532634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08372199045642915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5336123452030956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03044562452630284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7666021139964811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09896477334916787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7628918838188371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.2445069890440426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.00998965188283385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5367168234023578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6994948072596396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.960093186072922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6997274688405595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4631796712672758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8771331837766216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37277371159200257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.454176966017706, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21744168627343652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5145835486929702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.811448912151317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3383466348052484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36074243419063146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8138845163869453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.838266985382133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.465851714544246, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7941837883440653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7417376627825041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1150046950871273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.811448912151317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18560860348340713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20171791026281133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2101968634092717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6256263817385188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8138845163869453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0793109150298132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7412819802639619, enabled: true}
  - id: 9950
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
      - {innovation: 2, source: 2, target: 5, weight: -0.7226836790647224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5145835486929702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0774199837492873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.811448912151317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2452730410368158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26412965233815355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3383466348052484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41077900536477213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8138845163869453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.606962005010275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3089721894623114, enabled: true}
  - id: 9951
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
      - {innovation: 0, source: 0, target: 5, weight: -1.4674546848417003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6529220124295287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5777993274072584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5145835486929702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18537434760984384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7215395674553563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.811448912151317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8539596327542718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3383466348052484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36074243419063146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3016549096012584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9758932986617324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.50608117842317, enabled: true}
  - id: 9952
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
  - id: 9953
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
      - {innovation: 1, source: 1, target: 5, weight: 2.2928453914414475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8852147879556401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9471248638100591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1686198317353522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5145835486929702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6167511199204387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9886019559516479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.035556859014519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36074243419063146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0554198852091647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9758932986617324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1108218462142565, enabled: true}
  - id: 9954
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
      - {innovation: 3, source: 3, target: 5, weight: 1.2191038115131856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6186255843606272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.478577441366843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5145835486929702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7021767766155018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.811448912151317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3339957466235377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32800164771729623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3383466348052484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36074243419063146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8138845163869453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9758932986617324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.123155499030809, enabled: true}
  - id: 9955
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
  - id: 9956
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
  - id: 9957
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
      - {innovation: 1, source: 1, target: 5, weight: 0.4002166756502623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2097108100398768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374008536395569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05461947583868032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.844058217499508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22738021351670745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4233412813417163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9435122767785066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0935924338983656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1008093159738093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5321178628928396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6488345829866317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6996074034396864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8450097127120709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3549127276251639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.19353509313009, enabled: true}
  - id: 9958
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
  - id: 9959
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
      - {innovation: 3, source: 3, target: 5, weight: -0.02182774209733196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2871013272523911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.265228043993308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2220739968832854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9888459682626759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1021975520080263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2863173204994234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6304064374354148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7187800734098403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21805880128430077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9697418550126276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5876873755598371, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004422671241046672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.055284493012277114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31291894457889324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10576327142691605, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8441337903503814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5306305465160319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.789718812193344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38590840260674386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.994483980263416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7142267673684632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8142643648246009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4043833046181946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07437247213545906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46822786720247633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21805880128430077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2715937325970124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07724243124013952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6158536447998382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3465538219657067, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29658079075919264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9347746784713884, enabled: true}
  - id: 9961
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
      - {innovation: 0, source: 0, target: 5, weight: -1.8441337903503814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5306305465160319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.020551996511801993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2871013272523911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.913963269329024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1726600562583651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1972878389127763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4732741975380461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7438201255840724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6304064374354148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0667851800767898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21805880128430077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2715937325970124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18659986485550029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41987729234429594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8960770650111571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.406687865642907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22057108776986756, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6077143281694528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38184119166774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.789718812193344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3559652451237136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6909901900153315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.725235750559645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7142267673684632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2971803766702492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5012438085552273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7716651104548565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6304064374354148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6750593729055312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6582217190784478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4989453615995713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5246375083722739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3614076228435473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2276960384583379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43278760309016284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1860911861312478, enabled: true}
  - id: 9963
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7569893353448952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34052830555192204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.789718812193344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5791484035323649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.140382376215299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0598567687094143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8142643648246009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2810244729543665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10717390226306986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6369643232374567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8869258642931666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5811451731880434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07724243124013952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3133260391144703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008344252725212775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0581405773523509, enabled: true}
  - id: 9964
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
  - id: 9965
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
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010059147623789733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.478527890377228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3364182688095265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4981067213345112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7776870086537393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0908895007433661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3884935465552741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35558207601614056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3308331130512345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8421318375610363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5360942320165214, enabled: true}
  - id: 9967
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
      - {innovation: 0, source: 0, target: 5, weight: -1.1048770452258583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.079233014267063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1711652201486602, enabled: true}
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
      - {innovation: 18, source: 3, target: 8, weight: -0.4974517557633329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5784689098973035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5448082598293293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1945570777587906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5231158984804287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17891449538853393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03680041881650675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9040929545411583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3281653416936383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.916528902505386, enabled: true}
  - id: 9969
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2993181380664167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.474195306052228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.949101528261904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5081667184132934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7874065235673446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06843137294742019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9112441682974188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4604803485111474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3281653416936383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4266370728183078, enabled: true}
  - id: 9970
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
      - {innovation: 1, source: 1, target: 5, weight: 2.3753565385443087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.478527890377228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7252023152495148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.366021911859967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4007298294841759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03146430089300889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3281653416936383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 9971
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2032306725757425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.571464023073005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5802062179131222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6476546883364267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5195348314563039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1915630527026284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0065706613793037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3343396016699862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39254263513384724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7803953965575314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6694011437049677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5433836986620535, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2713814807120567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4591538072659429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.537727649335446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5491133015106193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.234136764129735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29965031272992837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30438520685548576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8372981047063588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2642587077443626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12811477905419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5360942320165214, enabled: true}
  - id: 9973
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
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07368455433712512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6343436511507186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7503038958582876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22386723616609322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8345757333700379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0054826306156373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1220056362695394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 9974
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
      - {innovation: 0, source: 0, target: 5, weight: -1.1858598767263646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.810568165713726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6587320295768788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4123652136482142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3222931773030047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5657184011895064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010059147623789733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.076382544990078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.537727649335446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5271693651018894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9364753032156381, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.234136764129735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5714772100863355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32576369876651406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10518897560249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.459819918288474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7216025811486793, enabled: true}
  - id: 9976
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
      - {innovation: 4, source: 4, target: 5, weight: 4.167045880940414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.949101528261904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1165431263882315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07916228423554805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9951704068454533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6932948863371114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0671821699252606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471218127562575, enabled: true}
  - id: 9977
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9846176994663653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8116737205135642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.478527890377228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9883358358248853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8496339694205963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2567090589836294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6616992472891958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3222931773030047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36218423879982486, enabled: true}
  - id: 9978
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
      - {innovation: 2, source: 2, target: 5, weight: 0.33979354500225933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.478527890377228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5431912719454568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8268018950937045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.234136764129735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3427130813841428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5512424516106647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28515129186316646, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.459819918288474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5360942320165214, enabled: true}
  - id: 9979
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
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4126937403110487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.213203658887256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060500521748295066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.053071319801357264, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.517080565703735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.041220738207676466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042964551272352325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35688745361921925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9705341438344844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2346396020789514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.175597954692673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6328906982797915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4740363749260548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.569913115066687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6437331707340503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6691948525908801, enabled: true}
  - id: 9981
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
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1548738092172046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29641705602948665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8326348132894641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2533540516598025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5601864921102452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.929872570910564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6866604704819965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7446178071751435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6328906982797915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17669762158327143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8211902529461331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5816282180777953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06740914261556319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6476920620792601, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3487878380978062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5802115123226469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43146672473149655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1984399955220164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0689365685486936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.826504218107079, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.175597954692673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.569913115066687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7523342164224205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6437331707340503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060500521748295066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.053071319801357264, enabled: true}
  - id: 9984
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
      - {innovation: 1, source: 1, target: 5, weight: 0.5802115123226469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13368396114300446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1984399955220164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6283582621550052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.175597954692673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7564741782663744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9026176210953409, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.569913115066687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6437331707340503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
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
      - {innovation: 8, source: 3, target: 6, weight: 1.3835231619758246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8779214084546156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0850940425300781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.907712666071991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2441521469167944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48377185121661803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060500521748295066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5961009061562713, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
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
      - {innovation: 8, source: 3, target: 6, weight: 1.1402633765315806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.637133679230815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.175597954692673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6886427166137035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6328906982797915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.569913115066687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6302422171440922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6437331707340503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19306575284674732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5074900535286984, enabled: true}
  - id: 9987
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05740067534190977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5954404135118272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.396128800594776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4883096421814614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.685288613445672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.95770677952758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.944022504903844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.794279275225444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1212135919328239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.583095494951863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7749035717062023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.119207469791493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10188660931008964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6555190410974023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.54768422643015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.186868095995135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4659326076910501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4921864662620754, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41989569069235616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4580141706792252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16347071219158793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9991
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6652231853862807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13947192593697355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6128365043111579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.509134331825526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36706851470019297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6780333281095514, enabled: true}
  - id: 9992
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
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03358766961018933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5953681230690695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5537635116597475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42279650865317275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9993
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
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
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
      - {innovation: 19, source: 4, target: 8, weight: 3.5736820230060786, enabled: true}
  - id: 9994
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
      - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3686232826879554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5994969892710875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1088127207066418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2846686930530666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6606675787908047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48965802806596326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9995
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
      - {innovation: 0, source: 0, target: 5, weight: -0.28172221547778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.49108977715078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22296160818225358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4046518757217987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0070724028713121025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2141067644010175, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5094936761047872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6412069412595678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9996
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
  - id: 9997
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
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5494544280301277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22005924163234047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7723271719308158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9389405078478905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 9999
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5218890489362337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8063262512342328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4911891183301602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8608176127135636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6895245120681914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0996483841239084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8860886361367868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5126056101959673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9814229189620516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8747969982521828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0889073065293897, enabled: true}
species:
  - id: 5
    best_fitness: 10
    last_improved: 6
    created: 2
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986]
    representative:
      id: 9803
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
        - {innovation: 4, source: 4, target: 5, weight: 2.797648541404098, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5629528218056806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6922093097676663, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44095329129074684, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8867930125079246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.759382145946242, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 5.156797273010435, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1308566457877647, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.0566321563673102, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.1812302092452423, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3842575603354371, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8129475387930356, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1058142698382312, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7273319965378906, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1908647265080205, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.01982085471923245, enabled: true}
  - id: 76
    best_fitness: 10
    last_improved: 86
    created: 76
    members: [9912, 9913, 9914, 9915, 9916, 9917, 9918]
    representative:
      id: 9827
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
        - {innovation: 1, source: 1, target: 5, weight: 1.7100825904521757, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.099497597065518, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4371028590710495, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4063360448802596, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.45050961391880506, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.5488571559690367, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8203765328778592, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9932154979701818, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1831731168230748, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6462020092181024, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.25567506235606, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9784670357793077, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9500677255506685, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.36209326659439717, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0371325056119665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0223014499440915, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.635838373040233, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.45949774453492304, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.893945614085116, enabled: true}
  - id: 85
    best_fitness: 9.925400016051281
    last_improved: 95
    created: 79
    members: [9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927]
    representative:
      id: 9832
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
        - {innovation: 14, source: 4, target: 7, weight: 0.4687261128919352, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1063846783114677, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.717409853417598, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.731896360751049, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.8362798027154437, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.010779380423034335, enabled: true}
  - id: 91
    best_fitness: 10
    last_improved: 87
    created: 83
    members: [9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9937, 9938]
    representative:
      id: 9843
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7377613303509798, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6796148908686417, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.703865823384791, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4093872759141073, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.3384620173182955, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30322893379920046, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.14038567688066061, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6261324631203227, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1692526016479663, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1271913796639212, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5539416713838724, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.778437821844554, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5817719293738242, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1753960657462685, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.234038847066761, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11483239572501053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2125136479227046, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3628920599297715, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9815400504559771, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
  - id: 93
    best_fitness: 8.375803246125079
    last_improved: 87
    created: 85
    members: [9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947]
    representative:
      id: 9854
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0534163696472958, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.85261889213418, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8666860262054772, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.5336123452030956, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8200971412549009, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.32519329564697075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0868791611815607, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6001722461398216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4139780361692218, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.206443222501555, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6178323435822597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5367168234023578, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2158616907097295, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.960093186072922, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.32019634634270755, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.6559221400538524, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0694073133549304, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.8786189672167444, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.03932277535069367, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7704801295277339, enabled: true}
  - id: 97
    best_fitness: 10
    last_improved: 91
    created: 89
    members: [9948, 9949, 9950, 9951, 9952, 9953, 9954, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978]
    representative:
      id: 9867
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3857421868718796, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8138669302996615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.478527890377228, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7856940115093946, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.293726513128289, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6308133202065653, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5720163933012024, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.234136764129735, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.12120346670957244, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.003986132369644818, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8629198164477672, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9017006019949264, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7477270974862167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5360942320165214, enabled: true}
  - id: 104
    best_fitness: 2.3572562335136733
    last_improved: 96
    created: 91
    members: [9956, 9957]
    representative:
      id: 9876
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5050805686491664, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4002166756502623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8590316233376862, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6862081571446865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.19415185483637476, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.15952687877987395, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8992593051870079, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.4028230059026225, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.22738021351670745, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.254221717748686, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7766085186761722, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8778393376208583, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.32320795018132165, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.10015785800463278, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.57750216866717, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4775504633113417, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5407968608998668, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3376601506786845, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4211913233596606, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.0613218874656956, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 93
    created: 93
    members: [9958, 9959, 9960, 9961, 9962, 9963, 9964]
    representative:
      id: 9889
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
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7569893353448952, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5306305465160319, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4761100541678621, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7564824062824562, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7285848418903305, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2871013272523911, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.140382376215299, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7142267673684632, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.905263262909937, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.5617982382967956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.8765859238362985, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6304064374354148, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6750593729055312, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9050373806983409, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8315600740126112, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.5834187212433433, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.517836877352, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3133260391144703, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.37038642237807123, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8379764360259931, enabled: true}
  - id: 110
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [9955]
    representative:
      id: 9866
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.244605128729077, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.122443274017958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2706769450329989, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5166993487656513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8324555093818797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1529393140872375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0274933538346034, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1331944319290304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7324628543700726, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5123824928185703, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5266001466814215, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9608652891379958, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.735083470409627, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.002166494394051338, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5749403411669599, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7542875023836408, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.06259855888818389, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9627691098861471, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9758932986617324, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.869573067623684, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9820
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
        - {innovation: 0, source: 0, target: 5, weight: -0.40845251337700017, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.8231446248325893, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.09732153404134336, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3071066817095379, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09227038340263993, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.003894611211181731, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.791080066343634, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.865965555776584, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7231273753983853, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8434300127714421, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6007323194988539, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.089388670851571, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8831515850846443, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1232085410498662, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2155347359335615, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.114390484673917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9565920573510112, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.086537508294247, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.27379700309205224, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.956868009485228, enabled: true}
  - id: 113
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9936]
    representative:
      id: 9936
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
        - {innovation: 4, source: 4, target: 5, weight: 3.616844388769716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5849027359358224, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.879267661516141, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5423020274834833, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.32495814645280696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.06019971886588538, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5484954254175209, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.754650326238169, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.999953473203913, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6585486417975484, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.07259181733342346, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3760600944580228, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0395154421104211, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3568646061241978, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.18129410447307082, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.370854816091177, enabled: true}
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
# checksum fnv1a64 326d8b348627b6e1
