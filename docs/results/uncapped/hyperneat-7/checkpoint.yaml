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

rng: 15827505573380218312 16415598703113495393 3537033536183226727 16822138331671644046 16950412616639042211 14913724446073209813 15690681076455156688 18170822126242801106 12771505158559092281 9977923843832848860 9798166445896555501 17080819237882697139 3271905347835763478 4813642431826557420 796267382750736192 15868970318365028244 16634326372771894226 18027086424795131423 14739826188822550331 14486737738432463825 1751292039045780036 4423614836490691966 7597404681497907352 4375235084810371436 10256995040459069623 6613869290681998052 7415037356781896901 9190583064900487901 3203951569317912453 10107849964384669859 17637784259897180794 500893951408245465 9481459241816771744 1562773596063265968 9223068331192889790 10793820068374404646 6729157365269028921 11636968849202258999 18271719970624478996 8532178177177421870 15588073943311158802 8532989408504518185 14889691814234687583 8885848145892139229 930675215046742938 12924838051369560087 540000539174451725 13334760469062009563 3875527477443154400 12107379382087801266 3553068130856893998 1588721806113526465 6897183836844883952 9990603636887885837 3277405174550919797 6707879063824945546 6612860176082327967 8624927866722718906 15336306311013441502 632307185618202032 4089641919521290865 7380637798482163653 16564057114988593789 537928761026489118 5315836273103183647 16812633418215830149 15386891257839717681 2772742657491163242 14817593819144173932 144036943559502523 14016687975846391282 7864691799157516254 15001828765369006458 6751566304034198108 7665381213910862800 6762106258876226191 1443627073149055488 18259100540326990277 12353697069429227392 7164113325760149882 5433375291514737110 5968711802197150639 11233626876275233861 12996299263718836991 13513092097059600400 12694415877044626959 15589936830161310768 13843703872012632372 11344429392645024856 326170068787389337 3886439464788857274 10386823123365003044 8008797649825410415 5245913202803611962 9971254247637696423 967251786655746829 12250513551499407951 11866688686534755725 16832735453191114325 12547052334413051635 16473830864456241161 18278159070444037873 118125800360693763 11541303015792762419 16711370859430150288 8416673104812101560 10483291546339346392 9138953339268913964 4308463913728983097 9434705635332729202 12920077973427668994 2280398656712985289 11797767539743732781 17693958884604964939 8682455553898869920 10994609362859978220 12223032287025692480 795336179983824924 14915559340419250866 10610153166952402522 13762616840915524683 9516787036389401352 5758182372664861047 2179732436105392533 13529091640425439614 9119932545763747736 82405218335419246 817641273168782833 14794682033812734152 17525839917666320563 1750642453986656348 17786817002244496476 13317944571310476074 9252033164631422851 12261404530961929080 3628916973852907188 10256168465369708365 3498105445727244809 10668843202607310028 8734339049733608249 6273309492088484545 170717432168308696 2766462387493581031 15554257666553566291 2944381931883648868 9292285175543163002 1558710051583777723 11798033286095610936 6685860455050671617 11639104369741634713 7370405912926486757 11365041471201078021 14922930038342179456 17327715933383790893 3952153755092168258 11503841948066074317 15782669676756627398 12541164019038467920 1131507561436519853 5473193365839474616 12854593735402340126 5626926456351056824 17472081636548460189 3869996018009911699 8302157689190609820 16228537686892910070 3226489436345712756 4781949260649608730 3194243109112113106 16851573482718550140 2496286442695476559 7918819005174674383 11326370943388749942 13703849308258968997 13442823308136083844 12876589067928097499 2541001800078312599 16057709844615065284 4746331907279636691 2449354766440812049 15422352973738737570 15903304220487304536 6608124028967483691 11778373728126704907 3474743770798849637 3841309288148134724 11342770782188638494 10095346169648341938 1031359285749124024 14434134903733348220 14793626357455390572 1544153071783935469 8104608806251507127 17241959540694414279 7630808596411967798 4461732827415336373 3956434579535088823 7143859496653653103 7803528859380056822 2656083446299950963 7062395234831839674 4026031768384484259 2738266982351583654 4959081201325206073 9572634994788614276 3444875122928877590 15015889831600403331 8556090324087174322 11111275552600006869 15989464894858546920 15716708529294112714 2162516637327940897 15404295826098544227 11951471928551053160 12961664116289945736 16930171176648485903 10079718718701799626 8426570889335238284 11941621551481014714 6265737192189980862 17712981343023975719 6999934838136339987 17733590369009438510 9000677410028959491 9250565530532805124 5674691250061323558 10331592857815609291 3204480337149036490 4494344335656656036 15356131206197645952 4850271662467422207 7760714038162394708 8023645362889134164 109870991044507387 7469466783685834915 18375631063695912519 6742599122688251622 13391293622789712969 16807225068443918246 1204764458568394129 1083065406932952441 5564641181970353297 1863265340843577055 3332957174465862006 18234256946375458880 9356546487298770014 8282169182052075308 2123297150916597607 10534505533103675857 14271583200522812667 127886001442587942 7120394907631046447 15649288885092542325 16231377680853017606 8570112185635822 3213314601555809676 17879908793164530348 3065645922075617525 5804105969603557765 14861062050676609886 12581359673205938528 8528456913769445055 2286104267922942828 8260434815960700890 13105760990054768579 14137472797816947021 13004819430906647348 3104672392100620201 11536575901934146599 13876184819931819305 6672442994040605545 11713655910025182266 13822314238404223819 16504812124309760544 4385892424424465117 16482188131292024169 4405108519794608396 6606708877921632565 1991255870899827778 13671130353683994803 9463217426048584916 15826543519473477226 1316208446099898608 10539392880860910470 4988748385411681463 583080445373607334 468381158889153304 10480892843362572654 2823574399996461265 3758954669811128607 13113339789772818721 17760213344795269329 16823364005720770728 9534471702416922484 17830726763392548611 2784368986139734161 1216763956834161639 18132810911821359427 15554270568632560916 18163332396815238941 5371868485738362716 9008007225883207562 7403986764167913309 12078248593396687875 14571486342315506124 6455535119514065112 14811966523918255595 1829971418606878207 846785952535801112 17113152289916849632 6693359910396153432 16833816213038342185 28
next_genome_id: 10100
next_species_id: 39
threshold: 6
innovations:
  next_node: 10
  next_innovation: 16
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 6, 15]]
  splits: [[0, 6, 7], [1, 6, 9], [3, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.285338407929962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.982185366111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.007191313273678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.22350496506918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9526112524273644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.902710991069428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39550470588312936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.468237326474403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5098954176228423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8797232295951734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.831836960968795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.546944026630938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9286043653498444, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5753651786834104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08074348928587294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7952043261040147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2326739709173378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9222776171766924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9981782863918368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.183002386925656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09614736306038962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1762728989153164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.701308913388085, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2071324983237903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.18490328646463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5477008458719447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5955126782177856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.371594394311166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05269711557540813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1582332644850744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9212362021685374, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7145907070299362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7794350236722299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.065022047105332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0577306073528976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9996496349772395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.041215801113595824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.429418440645793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.71604643725024, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2309910495377492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.452552027074951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4349703459682404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5450317112589227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9222776171766924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9981782863918368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4246374800389875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.701308913388085, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9542919045260563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5561589633557695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16710985061713157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5840881399914424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4318702485788515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1482724015402868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7693862182045765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12912521811690209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.295168047552169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0730283371804519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6797146344115589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.065022047105332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7654053191583278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9996496349772395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2081706493970767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2927492275853398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6261799270015298, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5844485537396906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2528049248322495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.18490328646463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6524327550742273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.293122843683644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19862612231846244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.803865835859578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1991923187068158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9745915632980386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.2971249579853605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6764384752092716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3063928420054853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2757572859221886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8040570096822484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2734687450753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.160888668720947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.150496791643018, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6797146344115589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6745416863365286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3517491500224903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5361861041460436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1878402294740935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6261799270015298, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3851211664231061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7794350236722299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.0149200677051295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.084416092562508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20710621833511655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421243861827769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.041215801113595824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8692643989768944, enabled: true}
  - id: 10013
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
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3352434301844316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5593729981216042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7346606112906502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6050854993719634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.546944026630938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.028417720800108848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06696574529701804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7080567642611832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4697873460847801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1512718898542085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7327603432305205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.537939218164154, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0718757153934668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5561589633557695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09026066084072008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9526112524273644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1482724015402868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.295168047552169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7888511902755111, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.23461286190083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5840881399914424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5934897584809633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1482724015402868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.151969446295724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13995033461371845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9061804497678905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.032018339885956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7794350236722299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7952043261040147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7080567642611832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6524327550742273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3358143191721691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2495021849888417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12406986356023064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.915211372850584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5771698594831409, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9974662689466226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2326739709173378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7529432121126848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.982185366111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7684927750850985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5221354610625315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.781730590009879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5015185731251519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.131157942407159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.22350496506918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.18490328646463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.982185366111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39550470588312936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8939401683580135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0730283371804519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.70943293983759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.065022047105332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7856983688055506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1833824423118604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6759434591822675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8982224743437732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5288956227697262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.712285750049844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6356095891242788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.000450386435108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2678204478227932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2734687450753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.71855434152402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055039860092664705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.345282252286748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2816905004264555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3451826077189405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.624398645976046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6435995734675406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.654326085901737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4830155799245937, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5995751402230712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.245379731555206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.000450386435108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421243861827769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19862612231846244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1166133576460373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5989325480239958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055039860092664705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.899048552930863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5785151616787274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2678204478227932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1166133576460373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7503778237602632, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4464394791159572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1250100123590931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2270210495279825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6499286572568987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9950962628328325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.00016202189487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.585131884102761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.891340729124809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7851028432252902, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23338866942563835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4290612715539165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.578299006995123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6499286572568987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9950962628328325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3448096448088156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2734687450753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7851028432252902, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6356095891242788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1850103832289385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.000450386435108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3611355167668505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2678204478227932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2798148082931183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9832805836531353, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6356095891242788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.000450386435108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2678204478227932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2734687450753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5989325480239958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44877717160901787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28647642935650053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.899048552930863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3097436105393466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3064294957565652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.800525775604988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1166133576460373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4464394791159572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.029478860808342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3933026627974455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7131057031659815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9219067948102746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.624398645976046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7851028432252902, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6356095891242788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.000450386435108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9574902442321028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4743481688148198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2678204478227932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2734687450753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5989325480239958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055039860092664705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.899048552930863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32591435405986724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421243861827769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1578800738627807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1166133576460373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26740369463038566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055039860092664705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.285338407929962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3097436105393466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2254786047253871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19862612231846244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5827823995063066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.000450386435108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2254786047253871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05599251881917383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2734687450753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.020580469602316, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5989325480239958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4290612715539165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055039860092664705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.188578086232146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3097436105393466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421243861827769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.834752743734979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.585131884102761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7851028432252902, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9942960026741182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7305437938319579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2554018053843159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1915352817666015, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.614949891565377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16308330704933016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.763461941079485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9858967969181681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04507917480633983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10652084993089506, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.649210399170566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8400264686727423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3631117528679293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.67516795722085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8545425217734346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.754940190156091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5865725171292218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.049730945828304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6073816757151803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.947275749390469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22868951585555475, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6423169897677217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4271236058446588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.286622226981644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.02090027386536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1677033562349127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.109066242098706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.106235702140634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06507674592176604, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.011246557389834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2020579688222433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09741396818203767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21148542585461716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5268078232621511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7641659304904008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.697799944981202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9648708819500287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.160020015189289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1561091519797224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8189832660615668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4079984528359155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.51309723228923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.218636596627342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5295020691437404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3926053127759377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4925049129718038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5627476752764374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3700091044263736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0788741454031048, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779012516109328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2448202610384864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5257849806487367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8021374082160877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.541234518797094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2260332754601906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.09588651797942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.171688493810165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6580711835739645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.923846018087263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0234310872830896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4702377943413301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2973425456153038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5322578508964457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3614322286346575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.898098590415146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.161583665343997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.682428738367775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9343049896605472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0450920567722376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.603543034585262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6313425312788532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9067227799484967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.372692062067963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0188791668632837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14081790935228494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.569922925854312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.839276781132172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.556611297567535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11599759176760316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4361978461964097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31504546230468805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.82800647933525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4094884116533394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9408186906302844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.857398919250934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2981652446553094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2258342262855657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.688579058196147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.126231373807299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1768562252098987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8865195515289155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.122912224297195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6394894106931721, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7947406773128556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.76425601721019, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.041406899095576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9004887768293539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08496504495307544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33554841066372687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8973681546353935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48187743982825326, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.091305337865647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2659466463800504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4496747393213067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.360556119558734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0084888506303962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5660055124373413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0357597313721396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1172865580772629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.3567546435220486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5560478585207611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9266800623090838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5891683339327574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.021604470852551433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.852839384767373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6992610665208834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3518662648924393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9711307311832579, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.355432548162129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.307431666001797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3990934766038374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.944898364089495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.911354359918692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6698424976934559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6113683096392298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.439278807150402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.422934987732068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.897658919543269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9460436312920346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7035534398523264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0255856160188408, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389068729758189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07482765548064177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9162447420015096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.65270160298304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.079061532432061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09180922312678777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1444101725375569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3876106897376315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5652053416484586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.787803364310022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.697638089987953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8385274412109821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14792387529586826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.071003618506824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44867075579347687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8155254100237825, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.368704139582276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6787249322808363, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34283028730399834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35646410890409297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6498370363461496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7587900727236705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3369067049273697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3888041374413345, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2631787610814298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4454209658615165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.822861860426651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8663170028850666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8854478982620053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.270550006747592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5961458681449872, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5996561017046713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.349197550666403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.037940243860049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7798310841016063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3134789479679727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9493868718328067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.798222871289468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2667488107327476, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4276200681497855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.337116026856932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.251366375137931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8128423991934393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.683201418593282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5386680497643677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.70758967195972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.07918115199523, enabled: true}
species:
  - id: 23
    best_fitness: 16.815524261948006
    last_improved: 94
    created: 68
    members: [10000, 10002, 10003, 10004, 10006, 10007, 10009, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10021, 10022, 10023, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9952
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.7974988066066477, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7362423841810091, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.552240066824967, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3066668835208184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0591136123012677, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2751639905008423, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.020928229593589268, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6055827854449911, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0553516998401022, enabled: true}
  - id: 34
    best_fitness: 16.815524261948006
    last_improved: 92
    created: 91
    members: [10005, 10008, 10010, 10019, 10024, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10080, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10092, 10093, 10094, 10095, 10096, 10097, 10099]
    representative:
      id: 9921
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5989325480239958, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3728562881161681, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7746144728444531, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8852872379090795, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2678204478227932, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5335987592411768, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1166133576460373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.355405444921818, enabled: true}
  - id: 36
    best_fitness: 16.815524261948006
    last_improved: 96
    created: 96
    members: [10001, 10020, 10054, 10061, 10070, 10078, 10079, 10081, 10089, 10091, 10098]
    representative:
      id: 9927
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.534535024853369, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5583511329873686, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.936947226442992, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.0486322548913005, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.1573168037926322, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0366756252801659, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.12198513295854714, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.32024679828885627, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.415609100496668, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6068486858854562, enabled: true}
  - id: 38
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10090]
    representative:
      id: 10090
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.078766146516145, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16557311446691347, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.825431057693013, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6498370363461496, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.45125255000566333, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7587900727236705, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8777259958338439, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.6432607304519884, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3369067049273697, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3888041374413345, enabled: true}
champion:
  fitness: 16.815524261948006
  generation: 76
  genome:
    id: 7627
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.285338407929962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.982185366111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
history:
  - [0, 9.208474937340213, 0.16770686624119777, 1.0633059140279966, 0, 39, 1, 6, 10, 0]
  - [1, 9.741759195869198, 0.4042916738475887, 1.5205690604565225, 0, 138, 1, 6, 10, 0]
  - [2, 9.741759195869198, 0.4374835084158724, 1.57690134672659, 0, 200, 1, 6, 10, 0]
  - [3, 9.741759195869198, 0.8051559087645553, 1.7388251190330843, 0, 300, 1, 6, 10, 0]
  - [4, 9.741759195869198, 1.0465889578330991, 1.805186377820566, 0, 400, 1, 6, 10, 0]
  - [5, 9.741759195869198, 1.3771245736982818, 2.1104442120969398, 0, 500, 1, 6, 10, 0]
  - [6, 9.852001226691934, 2.0429648002487757, 2.557983026269087, 0, 652, 1, 6, 10, 0]
  - [7, 9.919315258029023, 2.2252867056978034, 2.450260442137825, 0, 778, 1, 6, 10, 0]
  - [8, 10.413234133763044, 2.5285275294127483, 2.7247410733349735, 0, 803, 1, 6, 10, 0]
  - [9, 11.585792769403467, 2.1284770446518597, 2.8094051732928333, 0, 903, 1, 6, 10, 0]
  - [10, 11.585792769403467, 2.275569113574386, 2.841400758225072, 0, 1000, 1, 6, 10, 0]
  - [11, 11.585792769403467, 2.060035151015676, 2.5815605252216236, 0, 1100, 2, 6, 10, 0]
  - [12, 11.585792769403467, 2.231718593822812, 2.660816377156993, 0, 1200, 2, 6, 10, 0]
  - [13, 11.585792769403467, 1.8404409776772326, 2.3605893540323586, 0, 1300, 1, 6, 10, 0]
  - [14, 12.791231746608434, 2.0819106366846873, 2.5847440713901526, 0, 1466, 1, 6, 10, 0]
  - [15, 13.123930920919909, 2.6817557804208447, 3.289376184337384, 0, 1519, 1, 6, 10, 0]
  - [16, 13.123930920919909, 2.041844569369141, 2.615175524138887, 0, 1600, 2, 6, 10, 0]
  - [17, 13.123930920919909, 2.057822402269897, 2.4844658260254433, 0, 1700, 1, 6, 10, 0]
  - [18, 13.123930920919909, 2.347001092642793, 2.675494479257485, 0, 1800, 2, 6, 10, 0]
  - [19, 13.123930920919909, 2.268004692977536, 2.571527733124904, 0, 1900, 2, 6, 10, 0]
  - [20, 13.123930920919909, 2.637177614104266, 2.888158784189331, 0, 2000, 3, 6, 10, 0]
  - [21, 13.123930920919909, 2.4890772278440054, 2.8855298858567373, 0, 2100, 3, 6, 10, 0]
  - [22, 13.123930920919909, 1.8435308226587823, 2.4881909672533147, 0, 2200, 3, 6, 10, 0]
  - [23, 13.178708634673935, 2.142746267852397, 3.015979687807342, 0, 2349, 2, 6, 10, 0]
  - [24, 13.178708634673935, 2.287122040761079, 3.1477797693595315, 0, 2446, 2, 6, 10, 0]
  - [25, 13.178708634673935, 2.7731819886161584, 3.127838192828688, 0, 2543, 2, 6, 10, 0]
  - [26, 13.178708634673935, 2.7935930601740764, 3.27916721910452, 0, 2600, 3, 6, 10, 0]
  - [27, 13.178708634673935, 2.162528447596841, 2.741799898688787, 0, 2700, 3, 6, 10, 0]
  - [28, 13.178708634673935, 2.6739810526943915, 3.032371751657275, 0, 2800, 4, 6, 10, 0]
  - [29, 13.178708634673935, 3.56570100840711, 3.5243558212753867, 0, 2900, 3, 6, 10, 0]
  - [30, 13.178708634673935, 2.527344086866992, 3.2412445284803133, 0, 3063, 3, 6, 10, 0]
  - [31, 13.178708634673935, 2.803389382813105, 3.4646880513907026, 0, 3163, 2, 6, 10, 0]
  - [32, 13.178708634673935, 2.970871673680811, 3.4138035081571774, 0, 3256, 2, 6, 10, 0]
  - [33, 13.178708634673935, 2.603785751720592, 2.953304921234655, 0, 3352, 2, 6, 10, 0]
  - [34, 13.178708634673935, 2.408073808935477, 2.958485807572829, 0, 3457, 2, 6, 10, 0]
  - [35, 13.178708634673935, 2.4211809691557415, 2.9548311292215734, 0, 3550, 2, 6, 10, 0]
  - [36, 13.178708634673935, 2.3328438350638656, 2.7989032467348514, 0, 3644, 3, 6, 10, 0]
  - [37, 14.854920068828326, 2.387781913607984, 3.2137275253677555, 0, 3789, 3, 6, 10, 0]
  - [38, 14.854920068828326, 2.0769549574942747, 3.19106505693615, 0, 3830, 3, 6, 10, 0]
  - [39, 14.854920068828326, 2.3272262130309462, 2.8845849529348775, 0, 3946, 4, 6, 10, 0]
  - [40, 14.854920068828326, 2.553525510597473, 3.2617382265302717, 0, 4000, 4, 6, 10, 0]
  - [41, 14.854920068828326, 4.264741598841707, 4.488935329617314, 0, 4100, 3, 6, 10, 0]
  - [42, 14.854920068828326, 3.364481057880563, 3.938973523037488, 0, 4200, 3, 6, 10, 0]
  - [43, 14.854920068828326, 3.510287425472573, 4.133186648465652, 0, 4300, 3, 6, 10, 0]
  - [44, 14.854920068828326, 3.8277333868451975, 4.192013999638248, 0, 4400, 3, 6, 10, 0]
  - [45, 14.854920068828326, 2.7242865635609372, 3.63192876030876, 0, 4500, 3, 6, 10, 0]
  - [46, 14.854920068828326, 2.667335642410581, 3.632587530682395, 0, 4600, 3, 6, 10, 0]
  - [47, 14.854920068828326, 2.469185156208266, 3.3030688779908983, 0, 4700, 3, 6, 10, 0]
  - [48, 15.026680854749548, 2.3665416303551963, 3.51223581982111, 0, 4899, 3, 6, 10, 0]
  - [49, 15.026680854749548, 3.250792991206127, 3.9228963407623034, 0, 4973, 4, 6, 10, 0]
  - [50, 15.026680854749548, 2.347482483254501, 3.455084411150235, 0, 5051, 3, 6, 10, 0]
  - [51, 15.026680854749548, 2.4230744341556893, 3.498133809155297, 0, 5167, 4, 6, 10, 0]
  - [52, 15.026680854749548, 2.3619041287100635, 3.6475937376295695, 0, 5280, 4, 6, 10, 0]
  - [53, 15.026680854749548, 2.5731043209150797, 3.2004915956437245, 0, 5373, 5, 6, 10, 0]
  - [54, 15.026680854749548, 2.6364636148874006, 3.4300467951987206, 0, 5448, 3, 6, 10, 0]
  - [55, 15.026680854749548, 3.0467687560889107, 3.539122469094683, 0, 5555, 2, 6, 10, 0]
  - [56, 15.026680854749548, 2.4155111200680084, 3.2182132261212546, 0, 5600, 2, 6, 10, 0]
  - [57, 15.026680854749548, 2.1962849279662926, 3.0208678982704895, 0, 5700, 1, 6, 10, 0]
  - [58, 15.026680854749548, 1.9040164712134302, 2.6211440925097786, 0, 5800, 1, 6, 10.01, 0.01]
  - [59, 15.026680854749548, 2.2022057844118628, 3.1438915276069523, 0, 5900, 1, 6, 10.01, 0.01]
  - [60, 15.026680854749548, 1.9887064154253409, 2.8809367164956132, 0, 6000, 2, 6, 10, 0]
  - [61, 15.026680854749548, 2.119009788787897, 2.29206452158907, 0, 6100, 2, 6, 10, 0]
  - [62, 15.026680854749548, 2.770753620032853, 2.8718321748271602, 0, 6200, 2, 6, 10, 0]
  - [63, 15.026680854749548, 2.543702428525859, 2.632817463467715, 0, 6300, 2, 6, 10, 0]
  - [64, 15.026680854749548, 2.2347065556145536, 2.519088898771043, 0, 6400, 3, 6, 10, 0]
  - [65, 15.026680854749548, 2.4826723938594317, 2.688072344657396, 0, 6500, 3, 6, 10, 0]
  - [66, 16.73565155397157, 2.8978802444371103, 3.5772781198927426, 0, 6669, 2, 6, 10, 0]
  - [67, 16.73565155397157, 2.061426191475514, 3.2089628497420692, 0, 6751, 2, 6, 10, 0]
  - [68, 16.73565155397157, 1.7578958637262807, 2.6575975962053255, 0, 6800, 2, 6, 10, 0]
  - [69, 16.73565155397157, 2.0724256736040996, 2.7760252040286035, 0, 6900, 2, 6, 10, 0]
  - [70, 16.73565155397157, 2.547178016023755, 3.0455604679816672, 0, 7000, 2, 6, 10, 0]
  - [71, 16.73565155397157, 2.18645417433457, 3.1287599926067267, 0, 7100, 2, 6, 10, 0]
  - [72, 16.73565155397157, 1.9793026733737886, 2.9745423916454214, 0, 7200, 2, 6, 10, 0]
  - [73, 16.73565155397157, 1.7913108000054465, 2.7340277578835313, 0, 7300, 2, 6, 10, 0]
  - [74, 16.73565155397157, 2.082355769944815, 3.167736824107263, 0, 7400, 2, 6, 10, 0]
  - [75, 16.73565155397157, 1.5803171619176266, 2.620212748774428, 0, 7500, 2, 6, 10, 0]
  - [76, 16.815524261948006, 2.3468397761467434, 3.1749269310663553, 0, 7627, 3, 6, 10, 0]
  - [77, 16.815524261948006, 2.5208003598009294, 3.189079753603734, 0, 7700, 3, 6, 10.01, 0.01]
  - [78, 16.815524261948006, 2.1202597691694356, 2.9840684316296375, 0, 7800, 3, 6, 9.99, 0.03]
  - [79, 16.815524261948006, 1.8938966673392048, 3.3222037322158973, 0, 7900, 3, 6, 10, 0]
  - [80, 16.815524261948006, 2.066521296970266, 2.9461103196570257, 0, 8000, 4, 6, 10, 0]
  - [81, 16.815524261948006, 2.5002586170851275, 3.489782140287807, 0, 8100, 4, 6, 10, 0]
  - [82, 16.815524261948006, 2.248636025919959, 2.8828996243575853, 0, 8200, 3, 6, 10, 0]
  - [83, 16.815524261948006, 2.3879410228933393, 3.1760889714992917, 0, 8300, 3, 6, 10, 0]
  - [84, 16.815524261948006, 2.149765558039147, 2.971654880379755, 0, 8400, 5, 6, 10, 0]
  - [85, 16.815524261948006, 2.471519509260924, 3.119032933617363, 0, 8500, 3, 6, 10.01, 0.01]
  - [86, 16.815524261948006, 2.042713550933213, 2.953719999512047, 0, 8600, 4, 6, 10, 0]
  - [87, 16.815524261948006, 1.9774470192713118, 2.8555587259342263, 0, 8700, 5, 6, 10, 0]
  - [88, 16.815524261948006, 2.0086626328203083, 3.4140328038835626, 0, 8871, 5, 6, 10, 0]
  - [89, 16.815524261948006, 2.187273703142852, 3.101389766333143, 0, 8951, 5, 6, 10, 0]
  - [90, 16.815524261948006, 1.8009462880572216, 2.845235692814355, 0, 9000, 4, 6, 10, 0]
  - [91, 16.815524261948006, 2.726206566160869, 3.324492788891639, 0, 9100, 4, 6, 10, 0]
  - [92, 16.815524261948006, 2.0161879173809125, 2.901203558973083, 0, 9200, 4, 6, 10, 0]
  - [93, 16.815524261948006, 2.221896924468345, 2.88982157629745, 0, 9344, 5, 6, 10, 0]
  - [94, 16.815524261948006, 2.7717012234819354, 3.412397666324218, 0, 9438, 4, 6, 10, 0]
  - [95, 16.815524261948006, 2.693472963059926, 3.1340595715854187, 0, 9500, 2, 6, 10, 0]
  - [96, 16.815524261948006, 3.724985543301605, 4.2328942758099455, 0, 9643, 3, 6, 10, 0]
  - [97, 16.815524261948006, 2.480408395869783, 3.7958419297065737, 0, 9754, 3, 6, 10, 0]
  - [98, 16.815524261948006, 2.4032282988341827, 3.54970790703155, 0, 9844, 3, 6, 10, 0]
  - [99, 16.815524261948006, 2.7474757698556145, 3.6985444767641287, 0, 9947, 4, 6, 10.01, 0.01]
# checksum 2729cb81269aad26
