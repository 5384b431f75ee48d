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
  selection: random_search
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

rng: 2846689686326273105 17749385894965293247 10785826089730120097 5192297936757561273 9443974896500963332 9045982209452237165 18063218716834840047 6188468559274843584 12517823027568845140 17424513921463890283 11026376157310062907 968170357516305138 9412837132773346332 15827090483432800328 2449895163007745941 7324178730334321238 6174581698683870757 10863113557031217127 2001104891909586499 5842859779198024235 13818956387854387019 18086816485871192458 3510972083727336543 18017273706329310 3976416564071727589 56266218363275179 18207642391612728941 15913189643359653183 18430355689712164806 9831134218815315507 4718082864605664188 11516303069710073176 1270916284467083964 8083279541803977978 4939074350888761552 5358424316314285874 6711075473692210189 13978407338347556259 16966139177052524964 10774774307303997344 5843831127210892510 9500070136424434842 17860824770890346244 14991419531458337396 6602017262393337034 17212566395901871361 18313349986334335801 8863197805672461522 151814155588384245 4303467389197534647 761664498573988236 15022013645272643010 15863248506085943823 12597043923331678687 4386877694395410734 18200815450371902688 6403619216325585257 12567797071960027356 283715936158808849 2888957314960586478 4007706728641574500 15426436469363086541 12031713922823662345 8084706089364036092 9478271992016070313 8851718795101672019 16489585249360405799 9620393336696278220 6417013290061920620 13214864642733399328 13047795707448186524 2055376136026285825 8500821835420673991 16135481435180816156 7174672715198710828 9146268405960628592 12957012267743817121 17267614728877544980 14314722969617070121 14434326562034587514 10543958288387218113 14303669366415166600 4925952260275841865 3918504386097976333 6168179232191188887 1810132006689995952 5899651563805348931 2930221113611282527 5039715571020012590 8916198534855866372 2305076454598409295 16451740121431876948 12939744821941403067 10874888137880067706 338004426493099273 5545316712410148210 13270799332449815135 1699471125266945057 13504365928556870423 3811237704884027079 6280894442074335535 15746435680887651822 474018204553671327 4096119451537688180 4297224597561316724 14501103042394911437 13969842849011629047 17720572929744691321 4855507439817704490 10278236726650795495 13260220795152607055 8108102564023698734 11582167666080654122 6330846920436898658 12172899046062872164 10107148490989150048 4926270914236039349 9149070960034322565 5912302928179773522 15098695834270253837 10532791938874429388 14529761723465951707 2679287983835559537 423929185015767263 6825808077706172941 6151982136095207847 10337749515035592642 6768463312767447847 3543150668748832298 4315102709064474617 399837479547954982 13421995138868446420 7213854265520082359 4290152955571402943 13244788033192772567 4203535865750636269 14622877131641978171 2157147299254464329 2387360402371533191 18250311329163508081 17403319683954053916 16524784580629690970 13052112367750868411 9812535896498779068 11608566356246963146 5572368482845500883 7744716314977625468 3640577295597280771 3641860917954876539 7030912720578295105 3041507529433704047 13672092547542779194 9648981440379752878 2530580596592871935 11883727810370400740 3985083857349977383 13824232555798502714 2642146044772854129 1059410787133026397 14149766765724146922 11250866332097243372 5984211914459463578 9364196876983319743 3013007940326296587 17043162248339542032 1365694848180084528 349308730343926993 13963919905123208834 1741470605267858516 17993541328886316027 9888299564192536975 2002472566314635656 10118714873677324128 7423686955392369268 3454898259233277798 1704108457853676210 15525416277981869387 9454410660696716197 10030060780529754857 17594808860163535695 17144311540990339536 10837533950594945278 8589893981263877607 14837285796621255468 7976158237262481183 10480407068985482394 18211740152653319502 4619783932041489177 15379526673935931201 17678836409830059495 5623306615918554761 9303091999718900108 8150809834231947296 4466422113015912445 6121143742696068581 7604802382504014046 15875368064230837803 14053075976739989259 8361975915542609150 18239515756920334400 18438452159447227257 535913157905948498 17428860474104737932 17297150461809725474 2288780778256375651 3728507764111765411 9202757839705924309 17017123460059551797 6581998127205395758 9891743199514672614 8846638480239323062 13558020554891297145 9398467668842382544 16620379992467131693 2975857904851311409 8759909331071123902 1974522076027539362 17212960608001608021 16711604094354423619 16380704848365514871 16460243271397099664 4659672264856206187 16475357966055582869 7729252085664749421 5941365467458887503 620077813023753530 15691219887791825510 18056189096625966114 9578054025995636419 17894433598385839879 9687784637046217511 15305265188742147151 7071164779874684901 7354432639054516445 15253110098607214549 2139662947500046994 4268522159096125598 13102611778932279211 8831245280182479613 328053930952691524 4931985756831647244 3329892447882551091 4337347427295315397 16446817293758205782 15756700550105096150 5883289735456346299 6906778426486885790 8073995509924916475 12802971938557694144 17511253561750255941 16572056241568851965 409038213561903276 9965928317309751849 7614299071824262072 3332367802450206875 13215317829034545000 5334265201702213974 16425852893720422158 13299027770574094202 6980868412036912817 6639645064231741993 14488827013919584717 11402013945615236958 17657052973468134025 17670509674488896249 13103406205379139187 3242839759617858377 9910194870770875747 7079136329217771180 6655764258396855936 8301898856745339142 12075637440474150420 13110430733766353682 12771354863745127979 3821668983202653801 8109700334189020280 1575811396026591340 17040416325798085219 2195526897461693957 14237700589173495890 3441516562283851172 7132838053711881359 17936551580516401549 16416980602871374761 778226426924358901 8661498613906639014 1765400064991039207 8709725924830759315 2100260756489567377 9738070089049010137 2108254675325205993 12945941302471467721 5674520817801190203 10328627142691735660 18052601383061145215 4232137759509465736 549266195434544515 11366914149020230809 2003720593511213964 14049141740696546939 12860596862391090773 9011000380185376435 17703957262355887494 1358667599114271020 4318283476928686618 11663139878223180345 8555859761946839628 4267688339574981611 736289111771199764 2830062015283671954 10260537679846069020 15010626549139656422 12
next_genome_id: 10100
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1720537343451014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2809749014963221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8188020169356438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8062704522182911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2933367703481493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8249214310101902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2234034550180395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8733710805979826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14346017271525646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7089827026717976, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5654189504631284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1805903303101497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44720787772052284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43314279923392984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18500264331619354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05334058558960675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4766745162557562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30968901529594195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7312494559421217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08066493509412398, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.971670198898618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.305675645178636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8471381811155716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6644656199572128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16958165350378307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40907652325844346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6017378279024366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12620384671334817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48197360661806643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4850616464573341, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9687545258575956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4921304262130082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8836604639952346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9626856978969907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.315290655422938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05884238138652287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7862912457930051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9941392035393821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7763234990917409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39537197499067167, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6108239391236092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07122164758765148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7944875529716819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6471127622677242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06615880915174355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1428258393816748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41083239250309544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4599585081065152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7894435735079128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9603147712421471, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18159760547462267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6985194172262799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38440882319041236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4138485400622287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6090011633162182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12311124774231397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5238218526567686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5467605843046579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1932785624749993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33111600086674464, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6322157849815697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29374053684481183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8309803908330915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9555635484563436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06556765026850009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1860751086020893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9975637404243223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7213944451553052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3979478275951285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6343908711085582, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18800296571664377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1938520022768726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6071163376324751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19017168000738827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5123466744698548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3434413335992734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19757810930036945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22937233760499387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8357425949416699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8017330676778374, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8895009655862469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42889392261894055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3839883934915871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41588386161341795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8231605542638705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6435369870891454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49434691006221154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12749444073838534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6123684108868812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5427341262473415, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45051953174556947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9428325161817559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.012809551051828238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084971429982772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28190831254023063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9572981676030421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5407526263384215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35553133848885343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9385600914171675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29080551963421986, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0557611235090707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13095482558298088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7554797867831298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9254054562183047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5768778728735484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37338723592661216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48106605118102386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30135376799805114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09435346794965471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32377874030960085, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8527736025301247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3035272549081418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7228216966167924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6389011068278914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1432444305524614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6434333223097524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8443903392407435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.789423255100423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2424752975904827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7728710591686401, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28046864361170165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45470328639391266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6861948598011971, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8242118663403746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4186638299519845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2654810436214121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9739438905819024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12607211452143186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4383344823155817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9115518943308756, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9461939679025653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6824422265598968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9515615311104353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7486417247081028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8859604613294836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3645392967535559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24482277523221407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7233109087865328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5889854467972282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11508173527574139, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3824310440342398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.718860138209902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37525443848117956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27623476050074625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28593717870878677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12754192016489974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5759691547979422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7023745311289913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8012469347340996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31127725081659774, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8818216162507571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3935380772578725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9535159303703948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6192128738926252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5035859136637391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1790538258043175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7919329108677413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602581041452802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5936340351930942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5645254584455213, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19015643203060484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8385231170951994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8895362283958557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8578452078011876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.776220995586179, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29896588523547596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18731330959988957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5972371728602461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14967959725955549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.302587078282859, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.046873873755293616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43526922360927633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4282039909219646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5757164437161135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23211193259775853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6947000077270193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4942478859579471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7459740462020925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9676747942119095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20996202316350088, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2195916240246485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7451778500227038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17029471782537908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08062205338014605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38387503176178983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8927060986194624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.760653460665442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6274849857818252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2879877570365772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5504850006660988, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9497094703577955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10108835261866322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9077550065956701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8615312736971628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6968082818733763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04210863726323266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.972670822671903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3821214124496606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4744649120955038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7983998955483358, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6139805782291661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08239933843374403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8532547034650895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7458983621994388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29531775997094156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2106827825129145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8443444958647979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.055004190657316876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09505530741372525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12444211091513857, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11137482742482852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5335669628182262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48927013519461293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2651389427632347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4984952677069634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.052721306122778255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31283459817636317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39890785998015477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.596751903261133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48105837494202053, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3170588623087214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06842610086076095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3439675127344832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5444812123616245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3459185185525617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12204006658721589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5874865613637437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9521875270861577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36781187684601857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8670378810105213, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8072410462847452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.443476238641517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.945360848447627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5263883305256485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28129524809662665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9332621302269464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6584825117041122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7037218233355698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8392483025452575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48920738882879333, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6197333823162274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8629518330326045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3500399822348479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19037763192164991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9750670975967535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.529742375742501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32905844656859906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3851510967411915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5223278168600143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9285603445455828, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24123221364540148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20937839765928734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5118535364569414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7117245738294291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38924322374807563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3977869330923074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27973581743339615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.880247834641469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5174207427634467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310102311928502, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2267557000737972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7438962998594829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18353944009832834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19129629195527187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0629297881880333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029124772836903068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5969844679521086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6582227872861615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21043739551527496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3763263206205911, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6823288886424748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11298087561001036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5320655513832124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09590972088617011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4363481549912618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7562275226590158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.903954456706745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.543828676808874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06903854178493818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3605214474265006, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8491145470689823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3128671697879266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3427687954343057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5026247123194119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4558818917499099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07458039235673297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.094971463895418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5314598953722149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7611563003843662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100595122632229, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2708763128327194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28492107729979965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8576350861259936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43962186959248273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18731418777061726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09942574135452387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.341947591321621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13100707577127157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8395439700795879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8632453718423168, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7771154778669382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24469254905054272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6834414137478682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33804073206432617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09623846331148789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5738249323642244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17738416058097828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4090347335332256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3063650539631182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.025972815376074543, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21466232375945893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7499413800863965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6592425445413705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07455206678056459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7205699980272136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46714582151943107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5626989028279161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9064678144236074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6901518179997088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16684344382121874, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14022616786530295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7483903815847484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47791194918624424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45206157045064255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4183903463627363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44504098616646837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5512807280241239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2925505604544272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4019474425588052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8254873742557944, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9401193981543778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8974021585887968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629998252026126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29844380298779516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7789229634742185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17661206310655508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33207203677967034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3655623817151741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43738696968856106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9130092366326157, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3268108029461889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3486726491922667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5719019129213554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18109785674969592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7891368450774219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33914293970792553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0363198347885636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458524360514458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4828339707612985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39435784416646547, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06545126950836333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5546121113446456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6402182190795014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8878017502096274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9258624104085835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6732755899544118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7013263384030834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6343678776292381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14603323999484674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42078492070699114, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44647890649713484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9285988832496739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8342116061041582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25195615884684464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9746628107178261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.864416839747238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5899174420780153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18720104542799354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7176683267334529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3750259423736726, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27550149361394016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8209720615976941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9204015635057452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7503261088116484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5355687398508775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4768725378306251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5692582676758489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5463879360688355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.955915449725967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.586532196903049, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6042259984283938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24853931856994338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4349893317248881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0586223715040608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03425635068726374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7229630469289887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22158054362665247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34694555435957497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3305027691110429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2619528062946028, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5266658755287861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49318519426820284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.86987148059206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11548984812889618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8365106541509149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6040584316151769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44112969738168806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6468729937630047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.776887242941386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7271114484292251, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20412772132244972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5946109294996738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027596054080345267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.887169570960243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6730011268242133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6654655594436791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.552345315811027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25137987901614345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5957465229822696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5889079373396493, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17256363565377764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1107329550283449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.474185182976951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40220079219109417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9290587768544736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.014075458789294837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19997412179754037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5248261428980048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18164671894797824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10849148507986994, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9779227992530719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9366675278635015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47929239332957096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45012518485456665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14338796717921287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5460516998950797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5177052883164182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.599056254807496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6068270617520364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4491029938184301, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.829552142592163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07399732078152299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2047613147533489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10745965704130511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06058843367303757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9323359012550334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5999425815343926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.636138461380088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8914469874311663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8472943338747114, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3283904596401894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9857681337722592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1483292146561248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6465957428053906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8896414251822464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6168171842545545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05884124484849762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4695078201229992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13210261580303695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3906894610654592, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32009839702798226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29266952400916635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09244173153467838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47861549116045876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5905323561461948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01354536032530107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9650346148760087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7039340015747704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.446336675640425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7798594177199765, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5876060052408378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15547335569980203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11484518652941822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.871165461684001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04026979970954403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4161387374236061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12720094496838574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2909224639029926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8073377970222415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5565659674440098, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41741044065586275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589548785717045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027722554791955956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9773735073559335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3198789824525172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.656019596121608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8984637807062743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9451878577450679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9796626695520789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07262678004711232, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9635052542548344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.541414930979049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8439804394396215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39170062458936483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15182917706134447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4497713932018623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9285630963702913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19426714013974689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5616358669635284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4663233619195617, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6513396119275305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6463734179109328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3981593610582548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37001804378605696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0295826918076183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39447871045904925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47643820703691864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4052062691222176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0071231362827504086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34809055875131034, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22406104900891655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30433675643209446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.521292185725986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9929054400522361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9019264272681538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5527936822007451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22474693476674146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9674042104505953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5373225016654666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9313181703198168, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9534259304010517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30685994937987804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5022738078035889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9083905796144658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03165525357610255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17025268035856977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9453344103018679, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.692692834194909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2155024574795179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27918974821594933, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39451127139954867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3244777505579093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09465746927524665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6701157592291693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.522413484005289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7001819607361164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161751024532825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2005030870794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6556656447235001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7656138260792342, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46281552462865494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8360431436579816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1046543123978696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34512762927599727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38976502969781346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46977593637551207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5794790123714917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34762804742697573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42058555429511624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7246431224427627, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07681540957248734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3093929753657554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5107398020794223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8071218787704353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5507732917469763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6923615369898359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9424761019347383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.012129932743562666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6517338796767873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.911440558446668, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.797283574527526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7679667822228171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5945956340908933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3728894486434404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6068927006016696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49217013864610903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.644154601445557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6516673427116699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6508822900892752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4691969533251683, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8002081877569736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7756138033868631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6831458674117803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3338551487912551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6249246184982213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9599591379848293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04938366640326852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08657571738407865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.766203199415417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.00796349763014259, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7056539050847779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.523290257901172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9732173382268705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.954550667219711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05129731011588756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9635576578120453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8990342307691495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5126679700704917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2853799165606612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8793288178153722, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10975457385990328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.618725906905605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07983988134143005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6619702517234338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5798203646927624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.028178276203827624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6688623646635954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120172013176773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26412566390806447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7040906955753947, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.663686490482196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7620894457195484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6756459924344025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5605770317301786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7067252204270644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6933523523979943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4915400110029844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3221874562807119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.025976128932416964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1995809728660758, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9372057497435857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44238997864468055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9296647870316759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4111342574456349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7608739587375319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012672026411862936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4049588222802316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46510434301990644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46296926863795207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46516482549601856, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9668562910190603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8586039069357627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12028724371830912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9484279902932342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6778601225107985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3144807946894781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8285287831297268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3575098974503015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3131528797135552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12897514802735088, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4700496993343668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8186596708003118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31605337910929987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12284735908283695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8828114949791239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7739507196717481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.672394554699091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3030049004919897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9947035919867764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5339756309489041, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37263528781658706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9063446356192255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45341261522471665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8935753066971313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6674915468975313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.943520661572004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32311131109172697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17943649629022618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5234587089913043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5012396413614437, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6001418882208978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2934491423574588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1823892706415291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23920577827671852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.041737581254511325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5768294567106345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6190827379738082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8703115659392286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7685521067001018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8269092510894174, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7535647451141096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6768177535729236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1927406473014721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9969890474838252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37892291758042096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12146917041019911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12272799836006176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37812673040128364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4580480361521768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.705196098109182, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8465231454645545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7953779424600669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3510592623845432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.251861756902366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.040862597942688206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16502001557183976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9005316690003664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5573423659657843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6726110516749626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0366575260477533, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4357856232347004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30543837143658004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3067431928147828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8413442726022116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6919869836186932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5897001580948154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.435634796791212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35561781291242367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3270317307756514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9897681923806614, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8062407153320494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9386953088192533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2933610111434404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16808189802012286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3055575291041188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7236184247423467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7384546040006548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4045472641624217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5693677112494664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8191288984303475, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8474173189713268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23729451061232743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9247696445072084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2260435418536626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.016900196860497152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5111948317939337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6176475624542548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6689983068233651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7956315565507235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37985066073956797, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.993400397765088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7079125568017441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5792946094328808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3499304752408019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6537189637231398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04774609127906149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3017143088060028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7101136025637234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7927021000961774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35233181548038894, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14701756268656152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49348660626117336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.056444874147133284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.008473881838333641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8065678141030341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41333336133176646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6013502656060403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.845574446193331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6797330303308005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3524509221262788, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.387150926965645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31068830237416023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3430961411379556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38244865790014027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.287406154834261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08565271850668421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44732149923119136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23548890768446262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37111886567385555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31040917177861393, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18465856190685348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7077257843722815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2883937833710404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2893783165292094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6222758744371142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5564810255670383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1670726468707422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8135149230859122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47147491422281296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19489759638333415, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9535296147351633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8712836899116396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4685451664548177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9438982828883589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.513449158298948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.531113494745876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7345510098903905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2033812930086969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6612177581070582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09098610663815565, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02277066469254918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49377333764554043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2903285208052555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02013027904234077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.095289972170151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0021716081883813576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5871679347753485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7693493113455125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39105584234509494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5286123121714417, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8901822581149781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14304128081402623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19541827205502282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5530143391211289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3347806802342854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8846896022516033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5433204055139398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5893448910353913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31536550189580614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27354639803106995, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.929010850262685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5046413832152679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6692714553564918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12859654518805974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08969596041921601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21804051435036054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.859827583180895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4654550008292131, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9342052514111487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4634364533073858, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9149116665203056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6255968905053773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34335360704259776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16179218674975515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6156327875704222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8563319184207359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6134773918067926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980788288310921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.025069430563894546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3895395988582191, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30192532357364366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49462364304539896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7993558094027915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21149389068124824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8210695743150356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2539764109198188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43639969197182205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5781399249871306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.949305512979925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29694532192855294, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9298542689995852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.725497242202338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.384321347541563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.061687881061023075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18104230452738368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4101191269352369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3031697325462217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5007875883691748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944946026842564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6314875121419707, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5827170402296087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263888908287082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9336117234808687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8482903767975327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8502660985866224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04708294902449017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3026028541057122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8866526932022687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11224019115564965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27622124079607246, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2590396293750099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26848039084445263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.600212065251502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9613985902516768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7595443695530546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5241774806472852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8591028225746933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6601302845335166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24811110111949275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9772215003089031, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7428816341548594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24285142375580304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5035151850315205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13724866062294083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31271809621858004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7774997229562233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9968086918170087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8271769612732767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.150039939568958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6423501379516221, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9723347121184645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9437332040165847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24619597713174324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5161216599937646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7839731467695601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5698857999607596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29573767331756784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8739586109990352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09155550921357825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2853771337438509, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4910179967595216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5746376404096825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09117534643651726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9945747064547974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13635429657279818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6160401980115906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9880968473307727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9825060565200303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37107881481424965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6003838466795701, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7649373386776614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2113279326141002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7102499486751774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.332161203996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8582260913987176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802805316351773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4582758328585683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4829436359384387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15669635697088657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.043415870310066884, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4429100448057688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2554515698570672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7158311561366433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25295692447539286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6458944549878527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36739944193246266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7192904769174242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20927702076618337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4677035370143441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436871350448486, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12467114961427828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.675528619606653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9579293360852947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9706630217909322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08710578528555324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5308124500527955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4942628845247856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8184778673079081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.578628066118301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9331440358543133, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8425542960917838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6705625090345695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7398313059127417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.004053791832697273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5891367735971886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703655539222027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10132558302853645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12309343116347105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8304011930238482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7459218397661722, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7126809823983657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1048022333239087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3772958116718663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4638613177823401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7105497995371155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3927209765266819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6888401196896645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6696436365349565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9630727270536079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7138232856279363, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011395224189700626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5699821935943217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7804737281031024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7570493096950941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5432745314930063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110802790524903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49456817572313105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29081655645355364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7194628205125455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12227629916952343, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28718041652287596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5403771811198164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5885828228463377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2889249994481651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9811075003917227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49334667127979537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7467056898606792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47086958149742175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5133509255702431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25012294657001144, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6251400514810002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16883081283177126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13409329292773653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18844340723724073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03694449900413166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4020161339671964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.025010924705489268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.004825349758767139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7244928252748399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8170021267345629, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10467781360314077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.352957336028058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4919239620191789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22025010906490494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04986502597508591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.759250392295957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6258124703002637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7283857950152193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8181075018609567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8830658658577493, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27156345348563704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16624620322698358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06901629943622645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6475080526265342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11520095112743411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8458923514368868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8003903325187589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03266731147723401, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3786320290609788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.046476353252397073, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20879977509034386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279474310391806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7930825964195907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4268562758061216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19129035073854483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9957874139516978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5514973708135049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5159478185468365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0392339064271745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5093924645589485, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3753182240870707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9891780728658544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3357806218007444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8764549775409953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8576823781677061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7443007082752244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5356131156451316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3713779819477496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5530263645881928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18278476698670887, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8438666456029404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9644509776685883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021425548696718977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013943458198396597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.771431334241593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8931617038574171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6825959664564794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.060524918512893766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0738175812618933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3760251783226751, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7783877782407345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2049380106680394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2488455210789995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3961593183958487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6841028913583773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42993993986136547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10700124010207879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24069165958282723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22021380325148177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04660903204146982, enabled: true}
species:
  - id: 0
    best_fitness: 0.6439591888235279
    last_improved: 47
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9966
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.11755549943507804, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8779205454890331, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.184949632043927, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.964949055996853, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.016918323359855103, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2954307024864036, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8913408060793169, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6737429998549631, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6379034632145593, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9694661542702361, enabled: true}
champion:
  fitness: 0.6439591888235279
  generation: 47
  genome:
    id: 4793
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4160964373367291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6795136340845731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26939241800551317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38141858671337747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2813962972049082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15345284802453318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5479696500477449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.061188718763706795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424655915704909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12995869421368011, enabled: true}
history:
  - [0, 1.0536635950749549e-132, 1.0536635950749549e-134, 1.0483820400361766e-133, 0, 86, 1, 6, 10, 0]
  - [1, 5.678095746906325e-292, 5.678095746906325e-294, 0, 0, 179, 1, 6, 10, 0]
  - [2, 4.67798142608622e-161, 4.67798142608622e-163, 4.445517498970155e-162, 0, 261, 1, 6, 10, 0]
  - [3, 6.722303213283694e-39, 6.722303213283695e-41, 6.688607245638744e-40, 0, 381, 1, 6, 10, 0]
  - [4, 4.1897008937463674e-156, 4.189700893746368e-158, 4.168699754510899e-157, 0, 493, 1, 6, 10, 0]
  - [5, 0, 0, 0, 0, 500, 1, 6, 10, 0]
  - [6, 1.2625226961213389e-200, 1.2625226961213388e-202, 0, 0, 622, 1, 6, 10, 0]
  - [7, 7.848106746528372e-136, 7.848106746528372e-138, 7.808767617867437e-137, 0, 789, 1, 6, 10, 0]
  - [8, 0, 0, 0, 0, 800, 1, 6, 10, 0]
  - [9, 2.1612297043495524e-281, 2.1612297043495525e-283, 0, 0, 973, 1, 6, 10, 0]
  - [10, 1.2571989763649068e-200, 1.2571989763649068e-202, 0, 0, 1085, 1, 6, 10, 0]
  - [11, 7.134714483348437e-184, 7.134714483348437e-186, 0, 0, 1116, 1, 6, 10, 0]
  - [12, 4.985470363937103e-193, 4.985470363937103e-195, 0, 0, 1201, 1, 6, 10, 0]
  - [13, 2.0600726938973423e-264, 2.0600726938973422e-266, 0, 0, 1342, 1, 6, 10, 0]
  - [14, 1.1122434041277668e-54, 1.1122434041277669e-56, 1.1066682141118305e-55, 0, 1440, 1, 6, 10, 0]
  - [15, 0, 0, 0, 0, 1500, 1, 6, 10, 0]
  - [16, 3.162822084269438e-225, 3.162822084269438e-227, 0, 0, 1609, 1, 6, 10, 0]
  - [17, 1.234784687159995e-39, 1.234784687159995e-41, 1.228595251255824e-40, 0, 1726, 1, 6, 10, 0]
  - [18, 1.0746369537803098e-91, 1.0746369537803097e-93, 1.069250268461935e-92, 0, 1873, 1, 6, 10, 0]
  - [19, 0, 0, 0, 0, 1900, 1, 6, 10, 0]
  - [20, 1.8809160985957992e-124, 1.8809160985957993e-126, 1.8714878883544191e-125, 0, 2024, 1, 6, 10, 0]
  - [21, 5.461089904921308e-23, 5.461089904921308e-25, 5.433715848306482e-24, 0, 2174, 1, 6, 10, 0]
  - [22, 6.263436880254093e-299, 6.263436880254093e-301, 0, 0, 2212, 1, 6, 10, 0]
  - [23, 2.7412365030285566e-168, 2.7412365030285565e-170, 0, 0, 2312, 1, 6, 10, 0]
  - [24, 4.1086012622522157e-69, 4.1086012622522155e-71, 4.0880066400213534e-70, 0, 2409, 1, 6, 10, 0]
  - [25, 1.971419094124642e-18, 1.971419094124642e-20, 1.9615372319261345e-19, 0, 2527, 1, 6, 10, 0]
  - [26, 1.4895948468332062e-12, 1.489594846833206e-14, 1.4821281589778027e-13, 0, 2627, 1, 6, 10, 0]
  - [27, 3.0104943500089203e-221, 3.0104943500089204e-223, 0, 0, 2705, 1, 6, 10, 0]
  - [28, 4.918118289151896e-13, 4.9181182891518955e-15, 4.893465911910441e-14, 0, 2810, 1, 6, 10, 0]
  - [29, 5.620583176774646e-184, 5.620583176774646e-186, 0, 0, 2941, 1, 6, 10, 0]
  - [30, 8.36504561273065e-93, 8.36504561273065e-95, 8.323115295490824e-94, 0, 3041, 1, 6, 10, 0]
  - [31, 0, 0, 0, 0, 3100, 1, 6, 10, 0]
  - [32, 8.891064755171365e-216, 8.891064755171366e-218, 0, 0, 3240, 1, 6, 10, 0]
  - [33, 6.362737269383541e-96, 6.36273726938354e-98, 6.330843648646707e-97, 0, 3311, 1, 6, 10, 0]
  - [34, 3.1140309630814823e-67, 3.1140309630814826e-69, 3.098421687027102e-68, 0, 3439, 1, 6, 10, 0]
  - [35, 1.9400453685859214e-43, 1.9400453685859214e-45, 1.930320769159867e-44, 0, 3518, 1, 6, 10, 0]
  - [36, 6.693824913114811e-140, 6.69382491311481e-142, 6.660271694740549e-141, 0, 3686, 1, 6, 10, 0]
  - [37, 5.663596705467889e-203, 5.663596705467888e-205, 0, 0, 3783, 1, 6, 10, 0]
  - [38, 0, 0, 0, 0, 3800, 1, 6, 10, 0]
  - [39, 5.3324392799539865e-95, 5.332439279953987e-97, 5.305710092688094e-96, 0, 3927, 1, 6, 10, 0]
  - [40, 4.904761816134241e-283, 4.904761816134241e-285, 0, 0, 4095, 1, 6, 10, 0]
  - [41, 0, 0, 0, 0, 4100, 1, 6, 10, 0]
  - [42, 1.1089516457385583e-126, 1.1089516457385584e-128, 1.103392955868577e-127, 0, 4238, 1, 6, 10, 0]
  - [43, 1.5884025328407867e-130, 1.5884025328407868e-132, 1.5804405652449193e-131, 0, 4355, 1, 6, 10, 0]
  - [44, 4.01388783762212e-165, 4.01388783762212e-167, 0, 0, 4416, 1, 6, 10, 0]
  - [45, 1.0221470957074167e-10, 1.0221470957074167e-12, 1.0170235191038985e-11, 0, 4571, 1, 6, 10, 0]
  - [46, 4.1523367450141214e-168, 4.1523367450141216e-170, 0, 0, 4632, 1, 6, 10, 0]
  - [47, 0.6439591888235279, 0.0064395918882352784, 0.06407313028887798, 0, 4793, 1, 6, 10, 0]
  - [48, 2.256413243652214e-13, 2.256413243652214e-15, 2.245102830354946e-14, 0, 4805, 1, 6, 10, 0]
  - [49, 0, 0, 0, 0, 4900, 1, 6, 10, 0]
  - [50, 1.0344672656367904e-152, 1.0344672656367905e-154, 1.029281933406642e-153, 0, 5024, 1, 6, 10, 0]
  - [51, 7.293764328717571e-76, 7.293764328717571e-78, 7.257203876290381e-77, 0, 5170, 1, 6, 10, 0]
  - [52, 6.690711486083063e-97, 6.6907114860830625e-99, 6.657173873957611e-98, 0, 5299, 1, 6, 10, 0]
  - [53, 2.9627866247698817e-185, 2.9627866247698814e-187, 0, 0, 5350, 1, 6, 10, 0]
  - [54, 7.071406753122258e-84, 7.071406753122258e-86, 7.035960882027562e-85, 0, 5491, 1, 6, 10, 0]
  - [55, 8.300997541681333e-47, 8.300997541681334e-49, 8.259388269425856e-48, 0, 5544, 1, 6, 10, 0]
  - [56, 7.071406753122258e-84, 7.071406753122258e-86, 7.035960882027576e-85, 0, 5619, 1, 6, 10, 0]
  - [57, 3.6139195433102e-20, 3.6139195433102005e-22, 3.595804544307742e-21, 0, 5799, 1, 6, 10, 0]
  - [58, 1.4659860100222593e-96, 1.4659860100222594e-98, 1.4586376629462068e-97, 0, 5845, 1, 6, 10, 0]
  - [59, 4.904761816134241e-283, 4.904761816134241e-285, 0, 0, 5910, 1, 6, 10, 0]
  - [60, 8.656096227156995e-265, 8.656096227156994e-267, 0, 0, 6076, 1, 6, 10, 0]
  - [61, 0, 0, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 0, 0, 0, 0, 6200, 1, 6, 10, 0]
  - [63, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 6362, 1, 6, 10, 0]
  - [64, 3.6925623087657054e-63, 3.6925623087657054e-65, 3.6740531079553004e-64, 0, 6432, 1, 6, 10, 0]
  - [65, 0, 0, 0, 0, 6500, 1, 6, 10, 0]
  - [66, 2.929788863738355e-85, 2.929788863738355e-87, 2.9151031127945443e-86, 0, 6651, 1, 6, 10, 0]
  - [67, 2.4783631680478667e-189, 2.4783631680478666e-191, 0, 0, 6779, 1, 6, 10, 0]
  - [68, 1.3240205559218823e-56, 1.3240205559218824e-58, 1.3173838196131958e-57, 0, 6898, 1, 6, 10, 0]
  - [69, 8.1419142854e-313, 8.141914287e-315, 0, 0, 6935, 1, 6, 10, 0]
  - [70, 6.508652779188763e-117, 6.508652779188763e-119, 6.476027747781884e-118, 0, 7027, 1, 6, 10, 0]
  - [71, 2.7442675236975925e-24, 2.7442675236975923e-26, 2.7305117101388028e-25, 0, 7138, 1, 6, 10, 0]
  - [72, 3.4101438945902743e-37, 3.410143894590274e-39, 3.3930503338431617e-38, 0, 7241, 1, 6, 10, 0]
  - [73, 0, 0, 0, 0, 7300, 1, 6, 10, 0]
  - [74, 1.1412838543325475e-83, 1.1412838543325476e-85, 1.1355630972335063e-84, 0, 7455, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 6.82664697018562e-153, 6.82664697094379e-155, 6.792427972889037e-154, 0, 7627, 1, 6, 10, 0]
  - [77, 3.0135139624789296e-13, 3.0135139624789295e-15, 2.998408534211923e-14, 0, 7765, 1, 6, 10, 0]
  - [78, 3.869707366253283e-94, 3.869707366253283e-96, 3.850310214700966e-95, 0, 7864, 1, 6, 10, 0]
  - [79, 3.945282205193347e-58, 3.9452822051933466e-60, 3.9255062300076936e-59, 0, 7907, 1, 6, 10, 0]
  - [80, 1.1412838543325475e-83, 1.1412838543325476e-85, 1.1355630972335063e-84, 0, 8057, 1, 6, 10, 0]
  - [81, 1.5754270333528693e-83, 1.5754270333528693e-85, 1.5675301062642573e-84, 0, 8182, 1, 6, 10, 0]
  - [82, 1.862743774012543e-164, 1.862743774012543e-166, 0, 0, 8232, 1, 6, 10, 0]
  - [83, 7.820433611868853e-89, 7.820433611868853e-91, 7.78123319653586e-90, 0, 8363, 1, 6, 10, 0]
  - [84, 9.407246141653055e-67, 9.407246141653055e-69, 9.360091728714514e-68, 0, 8451, 1, 6, 10, 0]
  - [85, 0, 0, 0, 0, 8500, 1, 6, 10, 0]
  - [86, 0, 0, 0, 0, 8600, 1, 6, 10, 0]
  - [87, 0, 0, 0, 0, 8700, 1, 6, 10, 0]
  - [88, 0, 0, 0, 0, 8800, 1, 6, 10, 0]
  - [89, 9.36264434848045e-10, 9.362644348480452e-12, 9.315713504835342e-11, 0, 8970, 1, 6, 10, 0]
  - [90, 0, 0, 0, 0, 9000, 1, 6, 10, 0]
  - [91, 8.225340322773917e-148, 8.225340322773917e-150, 8.184110287086558e-149, 0, 9197, 1, 6, 10, 0]
  - [92, 5.5135763584895285e-43, 5.513576358489528e-45, 5.485939210225156e-44, 0, 9255, 1, 6, 10, 0]
  - [93, 0, 0, 0, 0, 9300, 1, 6, 10, 0]
  - [94, 1.022058630130654e-26, 1.022058630130654e-28, 1.0169354969664058e-27, 0, 9417, 1, 6, 10, 0]
  - [95, 9.152387059361847e-18, 9.152387059361847e-20, 9.106510143602241e-19, 0, 9548, 1, 6, 10, 0]
  - [96, 8.000630957149872e-181, 8.000630957149872e-183, 0, 0, 9664, 1, 6, 10, 0]
  - [97, 7.306095191432482e-24, 7.306095191432482e-26, 7.2694729297803995e-25, 0, 9755, 1, 6, 10, 0]
  - [98, 1.6894928086279098e-33, 1.6894928086279345e-35, 1.6810241196667533e-34, 0, 9839, 1, 6, 10, 0]
  - [99, 1.5953395012257956e-198, 1.5953395012257958e-200, 0, 0, 9968, 1, 6, 10, 0]
# checksum fnv1a64 37f81fd41d0b0e3c
