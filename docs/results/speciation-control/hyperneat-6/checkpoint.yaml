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
  target_species: 5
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

rng: 16072007107401860579 16519112020297938088 11798936385323872696 9080928612379448683 16202741790750852402 9443063194353913512 17658467833449448012 13896457063564611569 16596996080564772965 12199989953635268797 3630274497858547689 5114904171824540776 13430214946788508798 8361472471991736544 15859331267571712614 2200452477978365773 6995712717041951212 3204071282640914586 13174324199140471582 8653106853832637175 13530097904896699453 3911124096927060019 73878256089280960 16351629626771549935 2133500712528178323 5661383944799263395 8234677506189332717 14376273739492679146 13368059159476534459 16759447049059342629 14588019483338763402 13277312369290081293 13078783664415147423 6323715922517302965 15991164028878064081 1147446952592907329 14573608093341195393 6290862554163294868 14685010957006277542 79048278487929136 8892141971907966461 9447644173862156252 12731305130977399278 15879276247643549513 10032235275043187906 7985512925899136723 11801823797040835976 5108329466748024249 12609560111011656180 15950727195759554696 14986907256830569240 9803691542471940319 2675347903733290635 8386620906315958152 16154163221207447762 15635190350983922968 10170367529397592373 3106499533504812713 14489768383970928803 13493847046334986260 16869028930227854870 15151318737907046679 13303692157913558473 13436720672737735450 9773277517056730364 17178889623496067269 14021280746124379388 1512144516135580743 5707775360704041419 13510975953743569993 2755196501262921639 7333852200911748840 497872303628293916 15931862927209302243 3790256076740691652 3978607154636632171 8958047925162731016 17589057074711915358 6882279863159835358 15885888124090137155 13091499527897691284 10278651170655821218 10713304256713401394 7876616031404814699 7352961999941680128 7334623676030376118 6415205212346211085 4813279902967723298 16637741698189605767 6090973389448570717 14549451375004408372 1579946941646837201 15883878549489203144 10914983203683145290 4817327294940095148 13294053056968759521 11664303575890924520 8006533302069699178 16177059518728689958 8068496085559794834 8259812980149680114 6442186617644936289 1505922645689880109 11132529063840577026 1984854442105176648 15640244896325369000 7834898285838570586 13548572065658315002 9419416735972262441 9432363842482592799 15611550004371426837 9897635682129443139 17114508439792757111 15561433342316509933 484807310908925196 7985522578258930430 14905463819871244648 2892858688802208248 1007380370341804186 18372213748975187200 11758591720057977108 14719068137914545418 11480857538395853516 5739725557466199656 4305516456956039439 10895976842708938239 1091659760864460920 8798166662036234347 9835249914290338098 1696916467780286150 12165298018692017850 11063154780053593606 5767280825704477763 16611293513245103739 17412037623883037451 9084737184310519533 12701810362373701367 10858553878187409212 13309829561993016946 9488343082904021470 4518955160915313050 16776763036870690291 2476103135946092293 17894608243532438068 427475493910150869 17749803529469955870 15171049448777757530 7351828120170423367 958251622415275567 8003222518433130790 17140202651047055583 286894099135257788 7525191024739694204 1722227456341727785 15084156713346822170 6256435211911264351 8621150259091806981 4370423842955551688 13204949120051883867 13292976474255774965 2771077076563852949 3545693345345402295 18421718062145607475 10724949466375248946 1787734344629276884 18054699659432173654 9173212766869117936 15600236345148551859 14785422955651195520 116065601091216212 3609574959859652894 4590013224396229501 5714278814880763969 4480863038306023517 16920549026644405280 3340429390048812412 11237004962309039164 16187021776204023666 4148753665080726113 9256277693638696237 7346544378371480410 6723430678729272504 3218204809983671378 1755649381613336090 10522991059595628325 12940394914285515143 4748090259320877621 17447034644290975833 9511195223157093275 16151144629941772321 16576239056124894412 3500671548120070095 16726151812199382590 16953087425343412039 6005395866578549222 8174756335420243096 16580376030933817142 16333610560701246738 8534676373899485214 400984484178086894 10847078661020994277 7988591945847079711 4582239994127193831 5384536355768088414 17519960067750942172 7484753167177323949 11354542567935258612 16587157526564267787 10146474665281362041 2162454648939142905 11187871065779237552 9251011315754962588 10814162350305484161 17001132631961867592 7773656940724915104 7417569235911918701 4204145767232690776 5797908608843281989 15098650215169088845 3781049754661963888 633853065782007826 4531883429741839310 13855988552855593829 15701488228060958827 15466283503587604807 14179455603027596163 9041617587563452971 11840592034862395599 15535129142658536568 1376912894633386891 14556561030306649380 12201669397696243446 14562538954591051118 7045069113800184466 3394282119006472378 3368078833234363602 8037123137151677751 11830063780448403001 16020503469858704011 12873597475542288073 13874544600647003265 14871805976612519797 7129263351541041061 13319383371785844898 3110101425766894711 7281155230440315235 924858118096370371 280257374358816983 10468545061354972834 15157111406701718143 6194095443694939936 1173671272301688609 16702521435703791522 2874021164220448747 10630845115833790157 8816151523930492066 16483352662193241566 3578544909739976732 4667487429401001273 1161555844525837863 6552722430243453 11808279286023298547 8589928678825010985 11434962127073687646 9380556209820075995 13701138823058613759 12066146258737988939 14919721815819685414 8806286733784482140 10662561297288496714 9099294725722727433 11038666918805356919 754219085583820348 6751403232992480962 3537945538246032908 17064518349577941962 17329674014836395483 8620712108629426084 12288800150970065419 2740830512308896314 7104547411821480500 7945770633891449723 668389088054361758 7705991193148293003 5007372022933353929 11867507178310118681 11719181083828719144 8641136068907156819 1667659429740632563 3402228577559067928 16880081013210683741 7168481331699413325 3133261279814009216 10096163738117556085 7301435558631221752 16003217197738094056 16677073768920304871 3001895791267916014 11664265129079337323 666807319826833067 3299126639705577450 16967675316181020724 4964979771098182886 1285151879362057421 13158805691525262331 11669130619026469390 4243555550296984994 15837198498607667506 6904238899468564046 12004077545662412062 9071658621580730557 12997272290550842183 67
next_genome_id: 10100
next_species_id: 89
threshold: 3.3000000000000016
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [0, 13, 22], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 12, 20], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 6, 21], [13, 5, 23]]
  splits: [[0, 5, 13], [0, 6, 11], [1, 6, 9], [2, 6, 10], [3, 5, 7], [4, 5, 8], [4, 6, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9255078552152929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07815659655250329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5907837886423766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0278324489414532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1032240512346503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.142650429581258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2996685736016624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.211063732789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0868952836367347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5423334964164432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474450827270764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5467512637956164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1790261253221126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0868952836367347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2972520876757239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9255078552152929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.263757817086817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07815659655250329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2116709146510156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.211063732789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3906761715555116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.737504184307354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.920878098983154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4434190663951252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.455172627421597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1025327451294205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2667757928588481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9255078552152929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07815659655250329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.211063732789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.687904850660948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.861550688809153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6164199792992906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7220813389719605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4401532346907602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07810445339614103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0036233380183328667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19242889213766307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6198875807004203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.203486697394008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3058301626942572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.435554594029968, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9255078552152929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2996685736016624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6432148719263957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0278324489414532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0868952836367347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2550501593516958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9205174654464401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.043014323745942606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07815659655250329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5907837886423766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0278324489414532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1032240512346503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8220685607692011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13224440567125653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.125821868999368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119388268859864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6444754488619985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.211063732789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.24700256041524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.069243835304999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1501121431031323, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.074760094551352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14643665955270013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.211063732789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5122293557258426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13224440567125653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7398641797530217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2902134322392292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4410929157060354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5355745457285406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.24700256041524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.100654267033244, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5204513805887493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.836074489139652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07815659655250329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32231995502520827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7634058462301794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.211063732789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.897117485797224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13224440567125653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006966011838170916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1778531444636119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6524671076207549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1383781509421544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.24700256041524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1501121431031323, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.297765057132908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6292907510913934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05290178709451171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3428590018765571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9462743988563654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.24700256041524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3253163508575847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20613977448073884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5026520996704642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0150302300729181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1790261253221126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731049122753976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0467934327077222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13224440567125653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1778531444636119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6611763494782913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.455172627421597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.24700256041524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9163406488716388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1501121431031323, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9593945990793034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.1909053350196555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2118430710199921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0565052138720627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1790261253221126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3044781871774433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5720894242800382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0343004875388557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5266410135655755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.13655909038303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0736137211022552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1778531444636119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4410929157060354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.455172627421597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.24700256041524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1501121431031323, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2390785579990513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5780384188175147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4742470170196196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0036233380183328667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4410929157060354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.455172627421597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7732904502307822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7004937606370613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1501121431031323, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.91596567314372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4484296159194074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8251305128451429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.615536039093806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32231995502520827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13242654843414792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9375813014323173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2304223759864332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8319603987104247, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3316876177699353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16051872757525087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.403995888184906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9499620268949622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42603585440533515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5572910795015498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3128211255887239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4936719267719987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173112614545517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3939305925876475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1681124620189074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8928518343071437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248801792571862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5584955655198502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173112614545517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15518962275178994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3939305925876475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21696213273968343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.023971829827954094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1013709485638607, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17502598756768972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248801792571862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9352235710122372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173112614545517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3707574713627057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6511092261721805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2084007262409413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1013709485638607, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8928518343071437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.175309638910432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.038882149428287716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6045964480303868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3939305925876475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21696213273968343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6511092261721805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2084007262409413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2393892891487943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7119491275090228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0856085587019466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18240320825785372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.038882149428287716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3692987686503426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7736647793764475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02644682470405714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04184592607571358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.125923625789947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5527396715541736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06991337355496126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.071066156981411, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3316876177699353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14060014573980256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03297190004532283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560225656326471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14537929142079592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8928518343071437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248801792571862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.05270508737021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173112614545517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3541126808234314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3939305925876475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21696213273968343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8619725859747853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2084007262409413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1013709485638607, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.924567773044573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08164080103468507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00784520832286173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6739335472442876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03300145093667822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5862226326315316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.054867587584513045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1351418192441175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5527396715541736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5113936059886734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9225516607168999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.433851320518204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6612162939819104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7385171195897522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6739335472442876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08144004751901057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0576099852297622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14172088512063374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3372603606951836, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3316876177699353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.502191967641221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7379324950290254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00784520832286173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3482817204381403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9758480827125473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09899226806755082, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.0904992591987765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3696299222131074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.705735937011621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.054867587584513045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36001723359704624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3016777480063086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2745363752761576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.795322698722516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7060137850421735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.07664501376119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19040832034091015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7913882827156209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.028866020521092606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9752479576977191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.640497246703319, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5901829125326727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8129727359179242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4171415396606062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.444762158915716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19186559032892703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6036635792394016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487285816456967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2563736988430303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5106958896232816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2933909734485876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.256755436300205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3727314171623961, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.642114709424663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.373366989925351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8508448689636492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7637915012275105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8718857841408844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.459480898466989, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2720069002580175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.990897779004447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7401699340310481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17035937751592317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07033006242041462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6963292707015692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.545718282245676, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38160412104306535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06324374133084881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.853014347892374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17883727386005333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.703044424131189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.143223051730426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48189859133376545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.916633943110884, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2463660977930902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6478088454671234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7455800484149463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6153512979179994, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7144569291328902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6478088454671234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7455800484149463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9517523183485217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7630707214001391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40829607655981015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6516320597772554, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5399084159866758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8275074833171637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.224848182574033, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4494016909299678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.50167267173529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1471702932317207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4004780137011275, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.511964299274422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6478088454671234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7385349687175498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1766442354718962, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2463660977930902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.548632581413975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7455800484149463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6853713286637404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6153512979179994, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.947558965400616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08019075545018411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1778577700561583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45521956024964194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4004780137011275, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2463660977930902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7385349687175498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7291698440481479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8883017728007285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9910864675493614, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9531810296819367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2956498859183867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11417185582430786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4004780137011275, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9975088786241681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.770289339884368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0641415419643363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.209884024225612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8481292546932702, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1692919043497603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.082820052829624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5550124609252589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6281842341600229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.29593884396255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4004780137011275, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26842423856021924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8798613135035989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8253138770876463, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6798464253555884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.082820052829624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4695644814155746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.624954609837407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.100677335730715, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.50167267173529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6039236328970186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10222160799578062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4522610128409188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9910864675493614, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.811985202085103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23209192708672421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.50167267173529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6039236328970186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4522610128409188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7650249153769784, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.082820052829624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7385349687175498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2600681390385875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4004780137011275, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7735064205195343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.510353703506743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7455800484149463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11288214032259215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7685000641093039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8481292546932702, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.253452994921284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.858833918657428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0092124710833126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0652520719765628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3653292569105774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7685000641093039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4004780137011275, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061767091482658576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0044992859127921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6183251281938456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9910864675493614, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.233788913918913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.315536913160329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19131635823702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.50167267173529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20142060166811415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3041583254090855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4522610128409188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9910864675493614, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23882019497585927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3162815971256481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8240118611465963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.916469754136159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23420336159371347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.669624370291619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44704381053570674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6776189882505809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.287421406394595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8644661943633989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1823716249543752, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3569958204174952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45380944092386616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6906396544625186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5607880926959403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6374290329818079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7887281036287187, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3324194036547514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9879869831744228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.03311181149432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4910081555245197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.904494908315632, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15046687933977684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44032387730254086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8048863747959438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6239904696165235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4266799611028255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.389749873203229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5988612318815502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2282663289600761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1891793251633422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6962784421617996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9220250996818617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45409045460735936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5881303271747895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4145234410368339, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3600898409529651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5751264156923523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4602756293488766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1640166301674468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.499368707505955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3087226639850267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2183101229703675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4739640222814393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.508222387832972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4976919106831159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9681320788952796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46943901535669597, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9483472486764983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36613078563005874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3214321356779828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7259830828043923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8147587347792611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8134650076273071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.581658080425103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6440686286504225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4344279728601094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7207385526509575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4104507611742149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.384253853537055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3323547733273003, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11074514861304477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4639099555136712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5105648643967378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3715710826318772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2811204008600976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33397568796106003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3986593056123289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2423940031991505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47047502425632154, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4341349282975849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0802937049334953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4657086480495598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28360368212599996, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8348205028096207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4517486999203062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.008887678629417223, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4684707434852835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9410787201068387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7659365462008478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3616644255793436, enabled: true}
species:
  - id: 36
    best_fitness: 10
    last_improved: 45
    created: 41
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10025, 10040, 10043, 10046, 10048, 10049, 10050, 10051, 10062]
    representative:
      id: 9909
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.22355721627035302, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.734712251729956, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.350368325014365, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1790261253221126, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3906761715555116, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1874586113518046, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 88
    created: 87
    members: [10021, 10022, 10023, 10024, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10072, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10083, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9949
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2735695223415355, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.125923625789947, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6413910045869955, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07141408425357054, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6045964480303868, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3939305925876475, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.21696213273968343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5846016173921529, enabled: true}
  - id: 86
    best_fitness: 5.893185218141853
    last_improved: 97
    created: 97
    members: [10038, 10039, 10041, 10042, 10044, 10045, 10047, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071]
    representative:
      id: 9912
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3570976925105596, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.9727948669243176, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.348289852323511, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8745450325523034, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2725050347154516, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4011054469068714, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5244248583136542, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.279632134801079, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7969520651182693, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.079399152393579, enabled: true}
  - id: 88
    best_fitness: 3.6849616527064692
    last_improved: 99
    created: 99
    members: [10073, 10077, 10082, 10084, 10089]
    representative:
      id: 9947
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6362036889775176, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8757462472028013, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6521358218689206, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.395654356523133, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.11954306344416316, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3558365719138836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.15191458189365833, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6069903050813259, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1734930748796897, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08380982941374704, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 338
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10067071026508109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1226071462034046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7304704372043705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02591680605015667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28040696854880953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6488653997818756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7994063917561465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31252938002786845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15846598828985672, enabled: true}
history:
  - [0, 1.6298138154094244, 0.04972050525406314, 0.25258224360529785, 0, 51, 1, 5.7, 10, 0]
  - [1, 6.479937591655034, 0.21422074299935276, 0.9273262183192306, 0, 156, 1, 5.4, 10, 0]
  - [2, 6.479937591655034, 0.2727816523411748, 0.8849759766995584, 0, 200, 1, 5.1000000000000005, 10, 0]
  - [3, 10, 0.8012135669836455, 1.7004183205888799, 0, 338, 1, 4.800000000000001, 10, 0]
  - [4, 10, 1.3436569485603758, 2.2187024659072425, 0, 400, 1, 4.500000000000001, 10, 0]
  - [5, 10, 1.5836862570092627, 2.223199657044801, 0, 500, 2, 4.200000000000001, 10, 0]
  - [6, 10, 1.7903123002800365, 2.1614296085035787, 0, 600, 4, 3.9000000000000012, 10, 0]
  - [7, 10, 2.0669879539916844, 2.434854802325009, 0, 700, 4, 3.6000000000000014, 10.01, 0.01]
  - [8, 10, 2.6237920637737875, 2.9303197066929063, 0, 831, 5, 3.6000000000000014, 10, 0.02]
  - [9, 10, 2.412745886554843, 2.8216783100310807, 0, 932, 6, 3.9000000000000012, 9.94, 0]
  - [10, 10, 1.8439975713719545, 2.6286666490324166, 0, 1000, 4, 3.6000000000000014, 10, 0]
  - [11, 10, 2.9136728293930143, 3.0106111234545647, 0, 1100, 8, 3.9000000000000012, 10.01, 0.01]
  - [12, 10, 1.9336541268155891, 2.4375423703280656, 0, 1200, 5, 3.9000000000000012, 10, 0]
  - [13, 10, 2.249998450232755, 2.6664868601441984, 0, 1300, 5, 3.9000000000000012, 10, 0]
  - [14, 10, 2.5551294246789444, 2.5540371571262352, 0, 1400, 6, 4.200000000000001, 10, 0]
  - [15, 10, 2.257627819186964, 2.594926675888634, 0, 1500, 6, 4.500000000000001, 10, 0]
  - [16, 10, 2.5241886085394745, 2.556307087606051, 0, 1600, 6, 4.800000000000001, 10, 0]
  - [17, 10, 2.2413066938348685, 2.641502708735166, 0, 1700, 5, 4.800000000000001, 10.01, 0.01]
  - [18, 10, 2.860606944818079, 2.6425674347846706, 0, 1824, 5, 4.800000000000001, 10.06, 0.05]
  - [19, 10, 1.9412568802967194, 2.4207317682855614, 0, 1900, 5, 4.800000000000001, 10.1, 0.1]
  - [20, 10, 2.6902997280789047, 2.9366827935035094, 0, 2000, 4, 4.500000000000001, 10.03, 0.03]
  - [21, 10, 2.4816143745471995, 2.7857508261408355, 0, 2100, 5, 4.500000000000001, 10.01, 0.01]
  - [22, 10, 2.6457997644191944, 2.896722300017372, 0, 2200, 4, 4.200000000000001, 10, 0]
  - [23, 10, 2.6381134800863673, 2.8804268611418182, 0, 2300, 5, 4.200000000000001, 10, 0]
  - [24, 10, 2.0423715954475075, 2.5929010994605326, 0, 2400, 5, 4.200000000000001, 10.02, 0.02]
  - [25, 10, 2.8254664233907327, 3.195738136296036, 0, 2500, 5, 4.200000000000001, 10, 0]
  - [26, 10, 3.1652355128813765, 3.2636243553304474, 0, 2600, 5, 4.200000000000001, 10, 0]
  - [27, 10, 2.6714734121689427, 3.0042663643916887, 0, 2700, 5, 4.200000000000001, 10, 0]
  - [28, 10, 2.9132360312068992, 3.140125248661134, 0, 2800, 5, 4.200000000000001, 10, 0]
  - [29, 10, 2.7895879727881816, 3.1729303280910046, 0, 2900, 4, 3.9000000000000012, 10, 0]
  - [30, 10, 2.404416942533096, 2.9590897623945263, 0, 3000, 5, 3.9000000000000012, 10, 0]
  - [31, 10, 2.8411478398742553, 2.817606375895272, 0, 3100, 4, 3.6000000000000014, 10, 0]
  - [32, 10, 2.888439058603451, 3.123573597139757, 0, 3200, 8, 3.9000000000000012, 10, 0]
  - [33, 10, 2.165727122228985, 2.8804704507430743, 0, 3300, 7, 4.200000000000001, 10, 0]
  - [34, 10, 2.204309248436941, 2.7087192351326532, 0, 3400, 7, 4.500000000000001, 10, 0]
  - [35, 10, 2.4188354606990443, 2.7921327915164986, 0, 3500, 5, 4.500000000000001, 10, 0]
  - [36, 10, 2.3881450625975655, 2.8901008588373145, 0, 3600, 5, 4.500000000000001, 10, 0]
  - [37, 10, 2.847433225860994, 3.2580912220195364, 0, 3700, 9, 4.800000000000001, 10, 0]
  - [38, 10, 3.6363572791539935, 3.6826234017706336, 0, 3800, 8, 5.1000000000000005, 10, 0]
  - [39, 10, 2.621235320312883, 2.8300296898588195, 0, 3900, 7, 5.4, 10, 0]
  - [40, 10, 3.029190893073509, 3.0553719170241433, 0, 4000, 4, 5.1000000000000005, 10, 0]
  - [41, 10, 2.991748651263606, 3.0682945147952725, 0, 4100, 4, 4.800000000000001, 10, 0]
  - [42, 10, 2.5452452213880306, 2.801895543397997, 0, 4200, 5, 4.800000000000001, 10, 0]
  - [43, 10, 2.2423074864915775, 2.516771558610263, 0, 4300, 4, 4.500000000000001, 10, 0]
  - [44, 10, 2.4551434838737576, 3.0117735045112504, 0, 4400, 5, 4.500000000000001, 10, 0]
  - [45, 10, 3.1987170828212634, 3.4297211483313577, 0, 4500, 4, 4.200000000000001, 10, 0]
  - [46, 10, 2.873571984182961, 3.254695162364262, 0, 4600, 5, 4.200000000000001, 10, 0]
  - [47, 10, 2.353537060760597, 2.8131574479649064, 0, 4700, 6, 4.500000000000001, 10, 0]
  - [48, 10, 2.5889161828704967, 2.9636550458019064, 0, 4800, 6, 4.800000000000001, 10, 0]
  - [49, 10, 2.869574014261506, 2.9847691273366816, 0, 4900, 6, 5.1000000000000005, 10, 0]
  - [50, 10, 2.177201639039762, 2.8638984652748145, 0, 5000, 4, 4.800000000000001, 10, 0]
  - [51, 10, 2.542976980219641, 2.9217447763304363, 0, 5100, 5, 4.800000000000001, 10, 0]
  - [52, 10, 2.8651249290899194, 2.9748140026883365, 0, 5200, 4, 4.500000000000001, 10, 0]
  - [53, 10, 2.6345743747418493, 2.9213520386029495, 0, 5300, 7, 4.800000000000001, 10, 0]
  - [54, 10, 2.7253902661762663, 2.909173820185609, 0, 5400, 7, 5.1000000000000005, 10.01, 0.01]
  - [55, 10, 2.9700867729448714, 3.0589783112377846, 0, 5500, 7, 5.4, 10, 0]
  - [56, 10, 2.891012592260275, 3.1671162715452517, 0, 5600, 7, 5.7, 10, 0]
  - [57, 10, 2.7710385650481886, 3.392512371894997, 0, 5700, 6, 6, 10, 0]
  - [58, 10, 2.9858308550347217, 3.216655859087998, 0, 5800, 6, 6.3, 10, 0]
  - [59, 10, 2.543790854564383, 2.7519823344235723, 0, 5900, 7, 6.6, 10, 0]
  - [60, 10, 3.00816240462309, 3.0796182549894113, 0, 6000, 5, 6.6, 10, 0]
  - [61, 10, 2.677649803483859, 3.1201742084730535, 0, 6100, 7, 6.8999999999999995, 10, 0]
  - [62, 10, 2.955344134413848, 3.0201793195698046, 0, 6200, 5, 6.8999999999999995, 10, 0]
  - [63, 10, 2.5800313517085818, 2.86660981913731, 0, 6300, 4, 6.6, 10, 0]
  - [64, 10, 3.176707460725076, 3.236351376493388, 0, 6400, 4, 6.3, 10, 0]
  - [65, 10, 2.304906415710104, 2.9132829631968082, 0, 6500, 4, 6, 10, 0]
  - [66, 10, 2.344029168265864, 3.039029475448505, 0, 6600, 3, 5.7, 10, 0]
  - [67, 10, 3.161995336244037, 3.5208867869426106, 0, 6700, 2, 5.4, 10, 0]
  - [68, 10, 2.6687786336580537, 3.134790011447096, 0, 6800, 2, 5.1000000000000005, 10, 0]
  - [69, 10, 2.6212760301459825, 3.0557102065840773, 0, 6900, 2, 4.800000000000001, 10, 0]
  - [70, 10, 2.6436660028586196, 3.13082505893747, 0, 7000, 2, 4.500000000000001, 10, 0]
  - [71, 10, 2.555685923875598, 3.142295641479533, 0, 7100, 3, 4.200000000000001, 10, 0]
  - [72, 10, 2.4870330780122543, 2.8357290629091323, 0, 7200, 5, 4.200000000000001, 10, 0]
  - [73, 10, 2.988774023496992, 2.961832100812093, 0, 7300, 4, 3.9000000000000012, 10, 0]
  - [74, 10, 2.5954667057418703, 3.0782149692152094, 0, 7400, 7, 4.200000000000001, 10, 0]
  - [75, 10, 2.54556766305778, 3.0525470638155547, 0, 7500, 8, 4.500000000000001, 10, 0]
  - [76, 10, 2.750482120079825, 2.8676113427958945, 0, 7600, 7, 4.800000000000001, 10, 0]
  - [77, 10, 3.359615334982491, 3.2928740054367753, 0, 7700, 5, 4.800000000000001, 10, 0]
  - [78, 10, 2.8895987180607774, 2.9461498355249103, 0, 7800, 5, 4.800000000000001, 10, 0]
  - [79, 10, 2.4718257591169635, 3.1275713369749116, 0, 7900, 5, 4.800000000000001, 10, 0]
  - [80, 10, 2.6589126528860016, 3.2715191040124445, 0, 8000, 6, 5.1000000000000005, 10.01, 0.01]
  - [81, 10, 3.1053217482482705, 3.228024851521035, 0, 8100, 5, 5.1000000000000005, 10, 0]
  - [82, 10, 3.0365258864832576, 3.551717732607098, 0, 8200, 5, 5.1000000000000005, 10, 0]
  - [83, 10, 2.5024283720968494, 3.4140516675078136, 0, 8300, 4, 4.800000000000001, 10, 0]
  - [84, 10, 2.6633644902282536, 3.0994107484737077, 0, 8400, 3, 4.500000000000001, 10, 0]
  - [85, 10, 2.6132897055756694, 3.0884193487451825, 0, 8500, 4, 4.200000000000001, 10.01, 0.01]
  - [86, 10, 2.955881281164268, 3.1828339218129673, 0, 8600, 5, 4.200000000000001, 10, 0]
  - [87, 10, 2.6333774037320863, 2.883229685451832, 0, 8700, 5, 4.200000000000001, 10, 0]
  - [88, 10, 2.55308847378807, 2.8826603740976307, 0, 8800, 3, 3.9000000000000012, 10.01, 0.01]
  - [89, 10, 2.8758232258698206, 3.031981370339162, 0, 8900, 4, 3.6000000000000014, 10, 0]
  - [90, 10, 2.9095576767892437, 3.295532380240091, 0, 9000, 5, 3.6000000000000014, 10, 0]
  - [91, 10, 2.7626640699399796, 3.3253095277992273, 0, 9100, 5, 3.6000000000000014, 10, 0]
  - [92, 10, 2.790322652780932, 3.1887805204081685, 0, 9200, 6, 3.9000000000000012, 10, 0]
  - [93, 10, 3.1762865138347967, 3.478803578178013, 0, 9300, 4, 3.6000000000000014, 10, 0]
  - [94, 10, 2.9647885354100976, 3.1575649336221323, 0, 9400, 7, 3.9000000000000012, 10, 0]
  - [95, 10, 2.6210746924605943, 3.1658085467631896, 0, 9500, 7, 4.200000000000001, 10, 0]
  - [96, 10, 2.687907012272427, 2.9982329974660815, 0, 9600, 4, 3.9000000000000012, 10, 0]
  - [97, 10, 2.2682871989370867, 2.8042706426177753, 0, 9700, 5, 3.9000000000000012, 10, 0]
  - [98, 10, 2.4364225137746276, 2.7762434441050923, 0, 9800, 4, 3.6000000000000014, 10, 0]
  - [99, 10, 2.6320217493563978, 3.0100900887496733, 0, 9900, 5, 3.6000000000000014, 10, 0]
# checksum abb529ce8e4a88b2
