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

rng: 13824823992264790348 14153980552972509140 13650635196327642477 14341510577108515265 1747108609069542257 15874752112568874575 11590721651339730848 1587777813534950519 5615995877907066181 14077689575811116281 16316408553093560056 15415315766107906839 5314326652004266061 11141197455534732075 1330446720387499066 12281865641801927197 9444676165062928351 17372492316444226542 1994229918590423402 15143410810476575271 13823309481024307468 17943564356024611669 16622623073706664384 14299770857903003293 10216925785712108071 10511208733022179565 13308082304654516908 1914222371283587137 1262261583353644901 15958868776139539912 407177374565648042 6896080663045515126 13129422174045880652 10063164384091416318 914756692671545377 11683025688288232654 6748633322265486059 9814264026580876140 7699119513773822615 14875201865167646813 7286713144481849269 5433067205587979553 3193123453488858933 10064776207018862505 1175549945221896597 6940300135027144748 10022108449458679882 12538897982810712222 795830281398286244 6468224655918749751 3713725440682774885 7671289347806937810 437029182221686403 17391753298511364946 13501263579436767010 10542328116923614309 12963993382262441201 11578351899896673664 17889414846826298108 15132740573027915093 9218258748114369630 12406151873998032362 15670658449985894412 11945667761404078300 4539595269563489037 9420652536328217424 8605069426288894826 7536512809987391434 3292050442888916123 1182397835343010263 9589485220959471405 12653940538324619774 5694203800952432711 9907527553534786392 10228530655348327645 8955762043476126528 1776628174774446219 17815888003327575627 4824611342123416125 8587992850760955023 9455185531298298546 15560426456037374664 7670145604451134597 5620731220774709724 8672757832491183891 13148902207617357994 13645875122459252449 16412492332453190612 10423401810743987397 9307044765842326742 11216344847735172290 11099824030614734749 3573396813953518213 449052704535398594 7502299699872770371 7283726380228269600 13125830573049723876 13210480795337827900 15092235026285124710 10022264115639154660 12101663792664117864 17815615952111710052 16324540516260874759 5571216831715735547 5435929594216476331 15361824044098411288 17226109749951703463 7837190111817199421 17409587573954495341 1983996916378421793 14665368350995025464 7764576348730970167 3380531756711804297 15662862906694298187 4277737963154184146 17716817470795826168 5527334520140380200 5234602251136623898 1205993701872214978 14590520106662466548 11949794123787901427 7347254578528959804 10092543017064433638 2014903951057932945 2007412812049624797 5579067880253460349 5835548906499674008 17871152987647526576 6038189171379163191 15042162939930613004 6615080720909767899 1361821515637492780 17184402035233358198 10730046357480648640 3640589042009592433 4616166738867883764 6581554244161331733 12912166268576980404 18254828514940770585 379612012149525800 5847966169059421144 11879617364199054020 5750669742881690252 14419967874107871983 14735682002010999721 15667961524677107433 14439452304988889478 15914226526631409949 12983037647376763720 2995752405846673165 3499674974963621832 10881182515114834369 11982043182681379345 17898140545877694784 11038250610757292421 8946224197268198668 16703138607399512630 16346212683264259120 6392162892205136328 10314751811055286899 573389194636235551 2326854175647828071 17728052425816589925 1128449996418517805 11973112439915724395 12345906772139668161 8656642155642783185 7470537608444030299 8893787153726610279 12853031989020238040 10470500430386529300 13482823076240139895 2149327003578888940 12184305058398347314 11197425586220737169 7758887909255181283 8698925181335268981 15715213115207911057 54914353984980365 6341650547669820548 5225084644746583568 85234727790191746 3460056252396871000 3020661623683095514 8576731397034069603 15200575134751279450 8458839555079726502 3117246766671701513 16659144727538222227 12868287528606903051 5697087853157095906 2919603310705470021 16557278176864052959 6249501670095017705 2767609448713670263 12055102170598456246 5038991098530516725 8793225127641212261 16755230548064652845 5348954932649629173 14950053610933440702 15886111654794727129 2245273388702569836 1170619707503981660 8520962075743641663 14596282808254140090 3360091422872270965 10552782955804572607 13360314269362090958 17885097001630155244 16854764339874787495 15988558659874871109 13318617663363340846 2036980488670603805 1282876341952327382 1936979418428215005 1244357803688391113 15927008123876353588 8063196025405783458 11329727095781436518 8869126423041225270 8888305834784372116 7412979322191478553 3616192749191257733 3317880368427783834 10001784066568735867 12422498544095035507 11160429882750669008 17307333827600087244 7859445237785323614 9440175679604735358 6290194385395097705 13164993069885828613 556620518692595687 3932645393925772388 8248776438858226592 15070320150920507427 7225863271277245921 5878440589080749210 14513296799878950783 14902544141459452164 14426107457266805572 11222259160559251699 4033854697674634124 7095981266408538405 16983090741080434799 17277195805104490733 6185712652973136494 16365413255481928563 3722452812098081421 13258280279670103310 12752681995432633198 10216992062781827783 10213355468055176595 9728415151377328308 13947387247419730699 16426461054886577166 8321394927852680587 3980696462534883746 12828905509959471550 6647479320821690528 12710781081201741506 2078427260310959521 7355616299371284742 16617547752068140986 2698373676271128170 4035914599458187619 7216966697952552633 5458729449020502759 91670552855880798 10419535557843588455 15871876784355020995 4048438883022102755 15099991777589923495 16976753417603653308 2199201392576503534 3748199956631108085 16554985363353837854 158498504834403211 1315043598771600327 15295439151288180445 15384391593954214889 3038341093904539600 7330968805771225774 7816248059910298390 17274392432361844730 18000618073079094272 10792014928263283564 2964480494640933875 14703138428878549164 14271518580344850597 2814299673044596491 14206264283292573650 18354323240966478669 15772984139619486186 16753255804563939145 10252258995311783216 17340487051424663555 4591552457881533558 17643220437194777035 5491674506480293908 12570242798934213071 8622066723926320862 16012573741508116432 1359907791175051221 11955065073866785560 17595490204724944796 17685974123612828409 8848784411373613435 12296420253682414177 10624104969838254562 1562571084529802666 283
next_genome_id: 10000
next_species_id: 160
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 6, 23], [11, 7, 25], [12, 8, 27], [13, 8, 29]]
  splits: [[0, 8, 13], [1, 6, 10], [2, 5, 9], [3, 7, 11], [3, 8, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11835616920079271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0513417377178493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5032893121254979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3731246315575114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9214856972992573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08634432690013899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4659362005173559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5013509495820527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.785736459455114, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5215085834665443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0821335713266268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3775758106520335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08634432690013899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3094538074058486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3114565835372386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.006632100448942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2379652680588786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22826782348524977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7518599439582188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6672440119818166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.28808386660114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9156866047837724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8123823365857911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0602189581729826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.189034925644055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6468746280468369, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6700008101957079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7775989421694137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4097205172516363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6342244489167973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9084951187085508, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.013228136767783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24613486673531038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2132201903437918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9841511628451103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.587082772249737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3522919478703237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26990574207724016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962710578043251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8063329446901417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.28808386660114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3952779809032757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9092653670001409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3917230303164985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2174676196896934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276587883790944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39974438030544407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11838540399772035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7712077513786593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3942580832182396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5056794454084559, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.159618104832587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4927871404610383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7062437126969013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0641892009249143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8938994657628105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3952779809032757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9559779147205667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16062932406835212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.006632100448942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.28808386660114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39774854728051723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3735070642546035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18102512679305804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5426498280256675, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3716936604151323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.378596225428825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.159618104832587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8858126509418709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6858488978399504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12120105663002212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0679478374462499, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3952779809032757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304011414871159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.363529553288354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2202374435642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6608905711396083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6372618981517872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.218102504566848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3626419835666712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3223667745959111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1530435706749866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.28808386660114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3111326747314827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6805931298095383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7712182284716234, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8289801534513326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7399379539324884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3775758106520335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08634432690013899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5935990355253701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8618987211648754, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02160318281512645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2205804074110174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8727433633657815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5560308328601404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3769801619727176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3952779809032757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6979845772498026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4970473619502638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7087828882855334, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.006632100448942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.159618104832587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962710578043251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5409135557257094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2092168653449624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9824430220212031, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09756698712283113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.872262180868501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4143069184969517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.250756143099933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9426557470519832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1410603585981547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.170017952408843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0513417377178493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8343415590728513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.058793547172319216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2934758372564865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.687147242877144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9674419590672514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21775399235656906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1643736720129434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5094700591495336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6414911501480494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2731195981682357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0446989688156394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8878201963294026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9940619934362687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4419421662423408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995388716252468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08634432690013899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.104694350731973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9666522424240869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.185017807165198, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33454381671049344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1770691951491022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16621037983019163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2314275351142715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.068128543522393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.083571263684932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08634432690013899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04062380391890974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.737665889539532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0416573045113537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.387655598133601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6726152610689495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2443530399226166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2158100848793682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6752075618966926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09349338024730244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1297348542724357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6979845772498026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.083676064849638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7087828882855334, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.006632100448942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.159618104832587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3223667745959111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3532931589556716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3952779809032757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4410796959291554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4688409348832003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08802711162438548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0124089282975488, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.456456979044044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.496669738448764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.159618104832587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3223667745959111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1491224567742253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41284191762450373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7874245176131778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.28808386660114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48616109404285107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1830403137058932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6979845772498026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5360820126133989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.156853565034062, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9244424217612671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0513417377178493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5442629705595496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4260095381071842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48501611785289084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6777086939822987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5013509495820527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3775758106520335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.047770008008046594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7075409949557079, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17101860748917064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.773860291869053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1602754501403834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5483219633106997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43946082922975854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1577379733934381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5697536161720143, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8669555430866452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24097546980250673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0989434532462883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.638888863290288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0083141606808708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.439334154871576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.056810011715197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17101860748917064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.612386520664294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7045817027917012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053921603963680315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1723866648844448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9819068623370826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7473058376426466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.767675159071182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693382466833494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21654804958548665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2569982603221743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.522023790862542, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17101860748917064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1602754501403834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6845662511080703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376442585730107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.233526944397094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2832221727632727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5483219633106997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6310879894422503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43946082922975854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1577379733934381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.57291940418195, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7247249682485483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4979043951671841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2829696847277043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.023787581961360216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8819191292665217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07133299019609418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.872471391447168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16558210183522132, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3577751920713695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.060107678803142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6755669336146627, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6111963230149593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8344034936555969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5377927717980027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6089250440262662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7045817027917012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24097546980250673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5483219633106997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7573163483253111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4552088518868065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21654804958548665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.091161458371061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1014316525203416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.825196835448586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.8065587595801125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.8700565045941056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16649215314978658, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.406770762379483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06895556770596636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7316751717760086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1775099430868696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3216933430171188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6852310366180063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.766475899461222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8799826473636148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.952048267165045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5969357361434668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.313118031531095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505639890610087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1495431658747253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0957772112150024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0982653721455389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.055427358567332385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8950278365622126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.791083866711003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21831566440430347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5969357361434668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2721921193694885, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2201136185712702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6779154860282564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2427483153343513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.972024763145071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11450510216080825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3769400304504784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.098636320007144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2749824389455629, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8948620242327212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5149686435957626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.921785976615796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.018835927472545144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6779154860282564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11533374833299757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.346207580014963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.7329490190107855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41635275781157055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.374800223395637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.05851922094535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4419734203549934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45186098117113016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.063051707984167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.210239746111287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.496606023189554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3895060664799916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8305683561817108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.123528872815536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5714584681259383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5329462997766181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.142431484648469, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.851509548347106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7190793945599432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805184131907067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3135958114505748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18105235691812435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.708159261307661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07771975716475965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.826576762541669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.137763230904145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36996595593835685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7737439824449789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7291532362343812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.172237583447637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05003947114093582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6916685951097057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10511140917144557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.141086521532643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.254366252799397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5350639508671606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733197166188641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3216933430171188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6852310366180063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4983973105590933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5969357361434668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8506862922432568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2721921193694885, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.228351155374968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6779154860282564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5605214349698056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2653898076488705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3769400304504784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.769388471849808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2952733961080445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9191114250171613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.420755931917716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5398632208127883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5077839524320895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.497846737498555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7905446796510491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38321120971166067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8822580678275944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3887394041842357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4141421491217883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.372866515030648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.589644824102801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30352392884989643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2758262156987321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.900133754187844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4341877717322453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6451362684540226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9183925808763598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.091527345863222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3769400304504784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3021985216500607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.21783448042913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.584194326134194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359118306745436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2313011372727656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.672600978102132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359118306745436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9689238407877072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34033079865258964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733197166188641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11297615062046623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6852310366180063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.367193962662343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5969357361434668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6056843669989762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8981880648586795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2721921193694885, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.479265206818378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6779154860282564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6564049929761868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11450510216080825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3769400304504784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8080074364853123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0181528630766494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01455454247350052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.372866515030648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006965972016184652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.13839241283932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9801091474353063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41348032821431024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8952397791154136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8484948552100448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9329118931207914, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4341877717322453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.372866515030648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0972968144861617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8658984531304491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.681184015348887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41787738583332545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2758262156987321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.900133754187844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1400666931710896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.372866515030648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5370301344970105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.613685145238014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6694797717588522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1445287982648598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.772131527292045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8455219257871756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8624659162295787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8484948552100448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45386742268511765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.900133754187844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4341877717322453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359118306745436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1918400779854663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.254366252799397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0982653721455389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733197166188641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3216933430171188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9588910747796352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.775991103949523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9763749891020543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1506168661455032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5969357361434668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8833598064701993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3406836540138063, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.640814318078451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7194198322365177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8346333539786412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9481646143759279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09268628002233725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.39871787087927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34400393206658947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.172133426737281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0724581754329048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7870000320953345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.532580021174403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.346547683125052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8033187978362396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5173310345337057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150257200795199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.493669515465966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6556216695025798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4070833754045156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0835737078648844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6506962475316904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.532580021174403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.3407869914397486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5553343058344569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.363193988620612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150257200795199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.493669515465966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2960677799242213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7310305692308783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.532580021174403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7374082788398075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5553343058344569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05923570495560543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150257200795199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30781641603446974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.31182577201505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2523874285107093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10589905760597143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5198256168380998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1546772638101912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.7238847003434485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.39871787087927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3666382805313821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5154481715773159, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20559309038069112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8556130797318626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8717915897831314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.013839096578405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4420742481809954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8346333539786412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9481646143759279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09268628002233725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5553343058344569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150257200795199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33080840356033436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0233488569519404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.064511788414687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3489688380530738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.418021002184861, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43615650950030493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5003585761995386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6462852256825333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5969704489764456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6135803901288228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5657068738624849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5154481715773159, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.715549704968117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.493669515465966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7194198322365177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8729905710163446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7963430745518667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.532580021174403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4423961409373598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430698737463089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.39871787087927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150257200795199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.352686187121764, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.494320235323738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.029159220119523765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0378657115894168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9764998827443649, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.532580021174403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2394992610346354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5553343058344569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.166487789631609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150257200795199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5261213041385284, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.731793245871533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3922433716672074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5779240390040566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2727832208567078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3585831809516848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.418021002184861, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6180054403463844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1546772638101912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.39871787087927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09061912807001388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.595154432955282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0233488569519404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3243976042432293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3208904639989847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3230283191089076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43615650950030493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1546772638101912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.937499876206578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6135803901288228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8406261173619416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3666382805313821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5154481715773159, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7790976931926892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023040660206408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3425833838275936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07353869995202311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0053168354801025886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26806368190918495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5369827910839149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2695696431826724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4776216421681645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0564574703714488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4775933096025501, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.059769871659028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04332498633564019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2590364142097581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2649031536022937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6753539263106234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7392684156794949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6028922869779736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.087985266329783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7724881059402596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16330833831363556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8824071345875811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4925805295521201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2649031536022937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4027487380367218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17441435414544015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8749742633380293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3589843711237602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3589039707581606, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12460168620107182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3269727988873087, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.841967372098179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7724881059402596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21121984429735619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16330833831363556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5434963109269273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7158483457888257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11490567848532957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7689856013914597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7641985961969792, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3589843711237602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40628984058414314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21568973405180844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06318888067128414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7607605027010838, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06574766242753663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0170687027646217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04332498633564019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5918308180135045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47757095328118154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7585460388068256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5208726510282887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26102981316268165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7992756421171454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04332498633564019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6836269997230068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2649031536022937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6753539263106234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.986542874235994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04527711461062678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.682164798487182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.194849732027739, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8312469791744996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3425833838275936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34509851835320976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.508559983677555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6599101594309655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3560323431347807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4776216421681645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9713419536172658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1865630109459977, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08982428550727728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0053168354801025886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9060964630233825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04858008281817133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20951207313610637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4776216421681645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2059381820438153, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6094225510618921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4325836020808976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2577919655863523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1985393187835676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4208670695437742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.995894399764247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8889523214784805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5679175492628995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5759869404345744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18467457237188611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3589796102119662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3425833838275936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009658240574646954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21005082988187718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04858008281817133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.290482616820724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5291572280223769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.765111504073704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4165440474328903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22775742968331097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07703839982922078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08795286564007587, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8199629557485815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7724881059402596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16330833831363556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7179553446256701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8824071345875811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38277725423353065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0693153236831987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.024777608212592783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8749742633380293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3589843711237602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21568973405180844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4957208892457348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9711441468536028, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.087985266329783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6250666883580439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5434963109269273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4852885458197468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1749719231424039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48643031401016334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4027487380367218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8749742633380293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38808416966774345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0363764911997297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21568973405180844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.715394175677948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26102981316268165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5761997853319403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5761185038962495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4827981255224456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5668781622280878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2991247968640403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6753539263106234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6882556636428226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.33848791546625, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5947772955173088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.333970691145582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4845473551980954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.481800475938709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6486223385999331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22101163287176973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.042471694444226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.009621146943272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.8707610233845755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6524636653915816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714026099762472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8168443531098037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.78800129171134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.216440905948484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7212454587096355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18747010242456513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7790976931926892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3943547839394176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4027487380367218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8791378549211137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2209597345982934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46064999103352267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3425833838275936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.171901750202749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8432863182476138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2709352845475013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04858008281817133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.7699412548585096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7687254968180972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023040660206408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1865630109459977, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3425833838275936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7790976931926892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04858008281817133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5505875781393804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5203053613282042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023040660206408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2529053299246566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.194404528789587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8815645170093105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.892765601923521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023040660206408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7041721402726748, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08582801017604214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9131480921672823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7724881059402596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3791838611088598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7686492860304531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7765683736077404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1319162020556937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.004035680379332884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094054487120122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9684197319666803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0342718647188545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.560584180912681, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8426091634926733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21568973405180844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.047009096474835976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3645977615698095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5434963109269273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007528708457895217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2979611273479592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8749742633380293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4776216421681645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9076109489080975, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0502642296904896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17487103448534314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8561737791268322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4416512387169043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8754192576111529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7835407095005301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2350520283314093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37883368619478563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9369880548448464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8754192576111529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.496664858412923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7835407095005301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2350520283314093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0293133431828205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10612739446423203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.288926310612582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446674956250073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0928711994772247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8561737791268322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.41496726779191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2671729397283404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9967567557287889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8657370224081374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10612739446423203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7171828570650172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4666309193901592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9369880548448464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.311750016597311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.952059151990466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1770691671200884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20027550367563796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3056399086509511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9369880548448464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8754192576111529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434744847277116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.49294536534539, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10612739446423203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7823853247368822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8408175000638404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7412407604402432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9369880548448464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6469560495506033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9987989217001694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06931133799220734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7268218762171703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0972044770080578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8029127641983982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2291109078253845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3715456163976856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2288024771710555, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0430474131028804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4416512387169043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8201045496863884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7131554825543378, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10612739446423203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.748670445452484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9369880548448464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43362288713473457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2586266964182584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24688914951539886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26450469268241084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33917039982766484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7899644178815153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.710777249214938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.153436630760065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5996930176938746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1955261061322677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.4501134494263495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6872359612145076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.75610267570357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4097793768671623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.128541464770818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10040106162546386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.022045393302178362, enabled: true}
species:
  - id: 113
    best_fitness: 10
    last_improved: 76
    created: 76
    members: [9900, 9901, 9902, 9904, 9905, 9906, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9919, 9920, 9921, 9923, 9924, 9925, 9927, 9957, 9958, 9959, 9960, 9961, 9962, 9964, 9965, 9966, 9967, 9968, 9999]
    representative:
      id: 9865
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.14999423587944616, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1831100873235848, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.09780115957809865, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.49095786282253706, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1585642549104356, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5515176744200881, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.09268628002233725, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6872359612145076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.9904864852567763, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.272969762101501, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0576976027871172, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2772496938406115, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 118
    best_fitness: 9.345748312637776
    last_improved: 96
    created: 80
    members: [9928, 9929, 9930, 9931, 9932, 9933]
    representative:
      id: 9834
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.17101860748917064, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.773860291869053, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5665478042154373, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4330270430390901, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2256943253236401, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5028559444603928, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.16837455657202138, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5483219633106997, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4268570811365167, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.43946082922975854, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1786000563759303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 124
    best_fitness: 10
    last_improved: 93
    created: 84
    members: [9934, 9935, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9947, 9948, 9949, 9951, 9952, 9953, 9954, 9955, 9956]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.06506603222923871, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.454090194289214, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9236030550100933, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.884934959340026, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.32721657774372415, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.17642322789229792, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6034876655205914, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.11476123255556472, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.538423595293878, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8179692534431616, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 126
    best_fitness: 10
    last_improved: 88
    created: 85
    members: [9907]
    representative:
      id: 9864
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.14948870046467727, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.518738656275199, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5776048384030668, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7899644178815153, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.710777249214938, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6462335190483857, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7468657703452382, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4150985836948237, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.841788484765857, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6872359612145076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3982269216365635, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1234586637134305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.272969762101501, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4113240720355211, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.022045393302178362, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [9970, 9972, 9973, 9976, 9977, 9980, 9981, 9986, 9989]
    representative:
      id: 9889
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.545819692052913, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7724881059402596, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0704191862947465, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0053168354801025886, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8824071345875811, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6814105182434664, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7195247842663682, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11699997623986813, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.43776033732251174, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3589843711237602, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.497767369484654, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1974217216858312, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3768852610963186, enabled: true}
  - id: 151
    best_fitness: 2.7312475982029727
    last_improved: 98
    created: 97
    members: [9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9899
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0502642296904896, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.17487103448534314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8561737791268322, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.4416512387169043, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8754192576111529, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7835407095005301, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2350520283314093, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 152
    best_fitness: 0.5180789292996613
    last_improved: 98
    created: 98
    members: [9926]
    representative:
      id: 9861
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4116307541585831, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.26450469268241084, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4049049483715135, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7899644178815153, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.710777249214938, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5527748132155503, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.06546495115088946, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8894782854389292, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -5.119606293308086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7021859176285998, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5136752705420748, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1234586637134305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.272969762101501, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.10040106162546386, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.022045393302178362, enabled: true}
  - id: 153
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9903, 9918]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 154
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9916]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9917]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0513417377178493, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8343415590728513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.058793547172319216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2934758372564865, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.687147242877144, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9674419590672514, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.21775399235656906, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1643736720129434, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5094700591495336, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 156
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9922]
    representative:
      id: 9922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0416573045113537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.387655598133601, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.6726152610689495, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.2443530399226166, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2158100848793682, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9936, 9946, 9950]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1775099430868696, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3216933430171188, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6852310366180063, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.766475899461222, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.8799826473636148, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.952048267165045, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5969357361434668, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.313118031531095, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.1505639890610087, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.6307317290958947, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9963]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9969, 9971, 9974, 9975, 9978, 9979, 9982, 9983, 9984, 9985, 9987, 9988]
    representative:
      id: 9969
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7790976931926892, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2023040660206408, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 401
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7089018401009164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3571249398762812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6275337470761704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44499432317088905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03497570011353483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.010925050962390381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5495990838566327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8632597969468812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13123021689491177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.600798332506701, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18017792383392806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0631980387113358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2293397402377098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.004906961613464711, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1945899461707413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004612201133289501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045358532828007725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.034328396270502215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.047357268784256334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14526061268312307, enabled: true}
history:
  - [0, 1.4050153861458288, 0.014050153861458288, 0.1397972658156606, 0, 48, 4, 6, 20, 0]
  - [1, 8.375803246125079, 0.34186034205592675, 1.3598366572281537, 0, 129, 5, 6, 20, 0]
  - [2, 8.375803246125079, 0.5669346468674206, 1.4295768248266447, 0, 200, 6, 6, 20, 0]
  - [3, 8.485782116510785, 1.2690641633631428, 1.9911782398541682, 0, 319, 5, 6, 20, 0]
  - [4, 10, 1.6204045037618593, 2.43950885347677, 0, 401, 7, 6, 20, 0]
  - [5, 10, 2.260979399012444, 3.1265867646325365, 0, 511, 9, 6, 20, 0]
  - [6, 10, 2.240127981412963, 3.228032613994508, 0, 600, 6, 6, 20, 0]
  - [7, 10, 2.3641636496514984, 3.2122461118618713, 0, 720, 7, 6, 20, 0]
  - [8, 10, 3.155988017703137, 3.483647910499537, 0, 800, 7, 6, 20, 0]
  - [9, 10, 3.3477154003771665, 3.6831860695551626, 0, 905, 8, 6, 20.01, 0.01]
  - [10, 10, 3.8433443496844673, 3.737689117123905, 0, 1000, 7, 6, 20.01, 0.01]
  - [11, 10, 3.063412442532762, 3.5017730547108465, 0, 1100, 9, 6, 20, 0]
  - [12, 10, 3.0632314227867865, 3.353938685297938, 0, 1200, 6, 6, 20, 0]
  - [13, 10, 3.029840279524866, 3.534907040943027, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 4.091471359484554, 3.9804555159482318, 0, 1400, 7, 6, 20, 0]
  - [15, 10, 3.5443846514539583, 3.894980561584087, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 2.9687727235970236, 3.5413233539435667, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 3.929816975237826, 3.927402698238656, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 3.85081100198557, 3.890432638749811, 0, 1800, 10, 6, 20, 0]
  - [19, 10, 4.223906961585587, 3.8915074090116386, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 2.980493730894182, 3.452480620226651, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.593233311524907, 3.076735104132298, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 3.0812731731284773, 3.1711901405667855, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 4.022896805919735, 3.688517812838783, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 3.3456771075006824, 3.3713422971036326, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 2.840810877533769, 3.2829000866567912, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 3.2650962272822968, 3.6594915137532733, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 3.272164112659135, 3.3273905597992464, 0, 2700, 4, 6, 20, 0]
  - [28, 10, 3.325948699026813, 3.6097386459020644, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 3.178779939035337, 3.5960025246567877, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 2.9353031770147027, 3.2383475686185013, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 3.0163812195903366, 3.2425061820400947, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 2.5210338772714094, 2.994140985795499, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 2.9168410580153825, 3.0097832111983513, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 2.858483703632841, 3.3516384106531176, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 3.9495930345216768, 3.602778037183274, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 3.6680381592377223, 3.905453315118972, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 3.5781167003883234, 3.736219121536858, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 3.155350927122013, 3.556983460322569, 0, 3800, 11, 6, 20, 0]
  - [39, 10, 4.153761994529415, 3.98903441764699, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 4.8477266830784975, 4.416672303356427, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 3.1841144723459536, 3.9036163300926603, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 3.291887734703185, 3.6917916096112307, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 3.223809348526578, 3.698050335085338, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 3.788751033029443, 3.9672562054926774, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 3.4045042863054467, 3.69064874135596, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 4.3722308072094105, 4.0121873593576405, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 4.61790297745836, 4.132577998263551, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 3.429314345582137, 3.6664031121629916, 0, 4800, 11, 6, 20, 0]
  - [49, 10, 3.6065688251561654, 3.700384985811298, 0, 4900, 12, 6, 20, 0]
  - [50, 10, 3.5541862260804247, 3.91857194339135, 0, 5000, 12, 6, 20, 0]
  - [51, 10, 3.864732589404462, 3.6952095105103338, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 3.9131298733539808, 3.9092658245555847, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 3.4074429812465725, 3.8181417558789263, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 3.8596907582830284, 4.038610467076035, 0, 5400, 9, 6, 20.01, 0.01]
  - [55, 10, 3.3330061330551666, 3.7264890897442906, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 3.1205819477475694, 3.6499889081771304, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 3.120691168319164, 3.7555991727919915, 0, 5700, 13, 6, 20, 0]
  - [58, 10, 3.7061799808207216, 3.9869726158226033, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 4.631980090453056, 3.992083965064988, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 4.4828430817644325, 4.004951505587945, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 4.102867261302723, 4.07928213237591, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 4.342374143517594, 3.80067982896792, 0, 6200, 10, 6, 20.01, 0.01]
  - [63, 10, 4.208585078833298, 3.8495385930038486, 0, 6300, 8, 6, 20.01, 0.02]
  - [64, 10, 4.1032110465564156, 3.9574055601978726, 0, 6400, 11, 6, 20.07, 0.05]
  - [65, 10, 4.204574482152757, 4.046600322946194, 0, 6500, 10, 6, 19.92, 0]
  - [66, 10, 4.3279900808468215, 4.0659365374783345, 0, 6600, 7, 6, 19.98, 0]
  - [67, 10, 4.80408291226762, 4.146841980313403, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 4.292182263586185, 4.24284687704279, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 4.004263416413512, 4.00421255214302, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 3.502090375875867, 3.958051331029558, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 4.320759224234671, 4.082151475921375, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 4.473774639432107, 4.165040104828365, 0, 7200, 10, 6, 20, 0]
  - [73, 10, 4.5382913742674935, 4.245178391833742, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 4.596281142163226, 4.192233741177337, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 4.209590987028035, 4.034957002352873, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 4.111829425315104, 3.9880989756717695, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 4.212505181877616, 4.111554415369889, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 3.6435428856371046, 4.051948837924042, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 3.5275709507984083, 3.685841094324397, 0, 7900, 8, 6, 20.01, 0.01]
  - [80, 10, 3.645622543065148, 3.795251033396014, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 3.5003073066937342, 3.96755727663134, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 4.100115483438505, 4.031996918554005, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 5.193038143071758, 4.040240439974055, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 3.862355153869856, 4.296012937090523, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 4.7201706655613584, 4.200382100075369, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 3.872817904014296, 4.119757653540459, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 4.338220047938021, 4.2322216516976, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 4.229290760714617, 4.346413442355222, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 4.184074846618226, 4.381463047707817, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 4.781470068041, 4.357318170026443, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 3.8034774513128746, 4.278042675161537, 0, 9100, 10, 6, 20, 0]
  - [92, 10, 3.6779815288664452, 4.021450944811373, 0, 9200, 12, 6, 20, 0]
  - [93, 10, 4.864285399723517, 4.112131893262969, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 4.235318303542798, 4.195264063385038, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 3.8854382172925663, 4.326672619279377, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 3.6748735113991553, 4.202450274812408, 0, 9600, 12, 6, 20, 0]
  - [97, 10, 3.239340206477061, 3.8976576671833922, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.9770994933226693, 3.7920540832908185, 0, 9800, 7, 6, 20, 0]
# checksum fnv1a64 97b542227dce75c7
