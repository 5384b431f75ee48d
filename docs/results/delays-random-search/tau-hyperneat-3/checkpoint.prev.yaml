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

rng: 16516874592973116606 14933249104866285117 8971111614422469460 15316788069845614984 17852453466581152793 1887587886767869162 12450447554530586877 11350168958666952047 11929497812156630399 14757868952862163546 17519980681205953888 6050315744587933515 11328367171136367635 15692435188045385132 5241099332787983572 2234502269006024987 14567234536479082345 15525493563364703762 3562742340632062860 14985965389237845003 16504350725474311244 6204680844037431623 2398201829780650102 18277201812330755421 11249391089907593070 7126925588049490283 13128548568900197424 8962854774292574500 16896668350571594709 9668624746781074212 13925924030727238731 8507285892308562202 13106643849418696324 17633262827361842709 13552190903132044157 6461006577247302100 15621096723801848078 9807347126187081058 17771430926141354307 3134008795633206844 18204840632955347970 2224733410359789661 12711770243746633965 11902649885332676503 4406968656404956644 18358430111927009979 7680809195800541948 6260303365513804619 7867790231780478993 9264917560154411867 6240375882634890242 3567142380107193604 15466730952260889827 8951029727696751141 3654071779744991204 17018042220062813749 15539967422713920615 17439369159735399393 16170601247931434129 2827884131292046679 5142291579961652004 17552614695534269932 2130404565247333553 3639589152804447119 9831182939383284547 6568234818269512591 13059293279377031601 12470613436028713814 336261927659102247 101545438232288981 10555709384381535135 2228923650576398188 6540720726761101711 6057126607295046926 3058885281960473233 11575185714557930165 9276201639119491969 11720907696206119977 6860170133101964653 5321231589293917508 4104508550315750099 15515269866261587467 3060436538327129490 16745850877191852976 6582553853795710944 13473849074530742180 6375638214502849124 7314951937602076049 849597410131156177 12032008324222592839 10174948111312512543 16908133630739873613 5846360592787252837 4555140781139749769 7512639278754598278 4198813471145672429 8487817177051707635 1875213737007211243 10987955043981583824 11453865793255822721 11303638263959658888 621138792589240651 10294286842899238096 10468843153839372304 9977269343320394881 15880963046999652151 3781006467893488381 8650185182275767721 492862336377608159 7758267445111937636 16128814146149468029 13878144755947902384 127577747859734912 17946177359186476466 1860918302590811371 14738378929966216409 1893234594718250450 18155262306594101289 5626679607428547123 6886412568119619244 12905849570595520219 15932744015603389623 11603316070582593288 13135295088002563404 3524501435617434132 11170337518843460319 2861134404314121148 5536318677818581163 8171983335294117327 2072838862896000665 15223079584404420100 11947623874683119457 5986355447161713289 14513468142417112785 13585787538302714371 7976557449178940941 5303704597612095443 2005437183986232590 1397401227442111142 1715628628710725823 6584842176689383893 17174443663333675250 1257012525961061557 2585002430946659423 7750091265382720963 10775722747098484645 6815609179028839813 15671459478321323122 3550715888540269535 1525662484848887099 287118413062624482 3803371971683566362 15700187975175655534 3493211670396411762 3208788080166565487 5330408431088046519 18288193792694693994 15294480058758970627 16483811608948782731 5456947664873687161 5837757097665862166 2411361940075435194 5165979363858208078 9444225238695425173 1134483086623607008 3019768787715421796 3870964092843243503 15933436471036359954 15900833035666658004 4724327938554901672 2249973057257119587 5016101006906689795 6078865582102392618 16358567133255879526 11193335408350092951 10378993950782865892 281911562736500310 462911236892118445 2554390416703681197 3940729721397355455 10416474321870025756 18107306144123818444 4433755151111926606 284160485129344679 6608794541477326874 6050746307904461378 15220566471945205485 597188506920282620 7895388309173720980 16697040715963089271 10542367079490884514 7370663379195383996 12852199564245015638 29258926315806499 2727895245869243836 14875003488108744217 6733944822730855208 10215264685995779733 11515201429114415957 14534462414297861405 2544083958566768154 5939704017628135403 3221872967789400795 11871147643378918497 15521330823066508725 13154085412579599814 15702581845413114304 1108708619520614046 3059513586766811759 1490448148311012712 8393567292873531087 14589345801674053512 3842063581326959770 9507538758475793093 16607265574254149580 571908444655654417 9387199715824203682 5097566717143497627 14768158413055543453 6734327814360941289 16405507824783436360 16153282919345327618 2238385539359610644 1739917130093136262 966230995063158275 4820284892272171231 17139033944670880117 12673130686849465362 16554975650904180254 10163267145045546879 4270026815034234453 17435668092893815604 7175706004443703540 187222749320707615 11021929073882866996 3986273607625508532 6533359613918861302 10434769791590500441 1216888511012635145 190668404900882437 15571567776865113521 638983601620369700 9336997812538274612 5238489179934042850 2236959892576490642 14464093133480183585 1554223952494743121 4699231870771050216 12955648062084436841 5572005338527693877 7491802023186808477 7393511815186529108 7940484843509619650 12564938818608334352 17650897078234988915 2444748424087285193 6495529568420964230 5323569307863595886 1056161130914559552 13568485770976834786 14530227920507156383 342531312289432262 6451602540286365920 17796821227419598264 16827056184480894389 6460616834450812311 5193519676271159127 7142594950447190612 12372705506776423073 12025355756017774044 14824501909049716544 8863042239237714822 14113880535509698787 7332530743798704989 8873221436919050492 121153735506207550 10655056804048077532 5143640872472027979 15844362871079240143 1614736350410688140 8575993292928358444 11294093697795526621 4672573398876746010 7473785764150264047 9888292289775544249 565112763661923007 9783635280948300209 8551056861266108370 11632150052577101526 312995033882481509 7704309521841565364 8845568324164849197 11639593561171166339 7320655196100334580 4167797820238564495 2153665762929902100 13581972772492736140 14489508527536717170 9045604629638966247 10182679205957292973 11260422965145953573 4276637998012358982 14698175337527337266 7310715814423272621 2645883694449293665 251015661820628017 11095285845479254721 14263349372593093119 16019160259447176097 17185797428229440487 14797101225176844073 6164366983055490024 112
next_genome_id: 10000
next_species_id: 74
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.336068239273958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20924723039053572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0830066539785006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2733115188553761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7160260206744351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3384014126164059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6632668226912697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9897859627845578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5909886797791988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.523991687650756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.012779355860321973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17085163101609635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0494277745477707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3988409677435354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3236640356526099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2525897718214365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19300978595528528, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7663245036585429, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47247968247640126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1888922578184422, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21000477801460504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478245890167821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0003331600702185522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18876834641034246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5347245867354453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5973602387419386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39560838119884156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35170270096354583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4592604284236219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8119975884365869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8368520261654275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3483372887954106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08500170082937819, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.562506379855573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3674214556488986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23081957623527605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7425566184697854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6957175526882939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.914181025676863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9498787965574174, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.625304939161647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2858426610716256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010154215648103149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5131054756380495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6483250250366519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19136514045627284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21636346324266653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6995775648231324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5583596088174791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13898834547224936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6238418024009236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.854590807932236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5729333053042618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8719792635026491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0130857902071575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209291991381046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09484366548713341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9708106822330302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35519794452947817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2884111614462235, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6832806350268121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39490106878177045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9771824984411048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07533187544040043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5705310913481441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4113419797288622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.946619010396559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3059771746467521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9989809697059628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6449440085289728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1831081958884091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.767969256764532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7640012135367187, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5704956229992464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5255876751931021, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21873627802868767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9522030954309617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9418855897313261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47037260031864214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8485847005253202, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3081003917021463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.384318833613587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11288656849618839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22318181445432184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47265576890411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44578998150396476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.693791027079421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.017659228031183583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3983912021448146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22713038121881612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4715599971518223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9448710012509975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2659432081361448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9153334346186996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17588246191938728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6224709516128479, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9187601935208041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5669518577822532, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13837899336492177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6846977876508173, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8457953966260376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7933124745446329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.019824509066998397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5537091736886834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8866546269085251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6219024120971175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9665429711262785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8046371916224222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6133912750140007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15311199976806233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6922421593181272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6847109084784784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5531403470306613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5160574773782871, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13614183863941154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9400711960668313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4744560785690486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39357639958628643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7112029798380044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2799920956800739, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8229659123720259, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7181064401635529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4457592592988191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.272835983592689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6388338847505362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6247124818885212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02654142464597098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.010776617597600957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8554188907882163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3757660622529968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3405001500283096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35979975013945165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6046629840091877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8233411023041797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27501423063938524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5193134843334839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05917400874308898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5898944833800106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6422926118087962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37310320640491335, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5746933150701243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3075644150756356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17970712002101386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9851957693578202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12449693629303793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9871799940778441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4932410388264403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4460670356138974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2055635791471493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6495165609289868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7808021762266457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9614224745280093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4458426843523082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6454010032380912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.294719747101577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06949479184975482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5663159752100924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6157241069458366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6231329153125993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8683620038983542, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8965148797432181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.012458040924894664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8551823303733708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19160049754044217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5550180775392357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7964529629527799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.032094341448089425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6736818342808015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4416082361905269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23517919769791362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1753514867080972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8927502603880988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4412002345849162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3010216994213042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5584748760230738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6200898192405657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8740553688396671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5940540325778856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6304560827707792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8408810989845359, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38610798038693694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6582112465529779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9200440020756606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8718092157756412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6947726965143379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9013943630266439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2600452393754713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5031565171741499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9697357479408681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17982350882149412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13760406295928052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9574953357120117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3377862609323874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05498764758758212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09609618973556677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8008203045190461, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7306645888951799, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49281539334832747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22131609244235295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9781288003446129, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7158404905726607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2425507540851246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7349985150089173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6587564353923283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2676107437624444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8398225509444364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0275728974040379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4963555089013454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43820696181124696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3903514483437198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9924292486305522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5556140920044559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7396646506554059, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32522419220812027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7086266487821804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48360601117465984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5473619277691792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3992410649988085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3756988135733148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37289223605349187, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8139085896215368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9604746351237927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5549571997683509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14964628738908825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3997596710709499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30710659151432407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8605452668141105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07238009309940585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35507405696286165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.937932189773377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4864366889381382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42531668325935135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1113885906455252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.618029169689688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9638412238604033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5087629002526841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.757080267003784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6476586409708356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30174403644192904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7973640924601937, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42703199554781746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1317920099658525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37776590025025025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2459340261647942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6533904489110502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8672011205850252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3649520555528707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8787789920789095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7008131559976709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02394852152583571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.833359828777982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7228719227143723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5062656333038931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8520798718955254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6467284237085729, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4749544848195466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8054239304372921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21728783185051115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3434102616629324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.025611757744901542, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33597087238330725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9396570535112145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5704413836288185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1015099871867764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38007926559609273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6336729575478426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14632314292487014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39779024034737454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8007154345668495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3599769988489774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19783329950452955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8136497613665312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04090850977585703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10927249510903048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6029940516027272, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4571850960188697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7105249589857918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.539552087826493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8960011300400028, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.972185424423754, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3599149284155867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6263247994924916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.376803577144011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6429535854572563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004201209798321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6470661108467772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7090397237840642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6054297667385355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7786967325204905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04840960092223301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7476058583167058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6168768863442609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.041932655549851594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6466478014792516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6294137943979898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32909062120779664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8795816894591295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2659424657542888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3773294711980024, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365999909354426, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7902693360193249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34617827035882964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05497324110507695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39766449087538924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1376169806122225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7644353982579595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1960835963848213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6896564954044568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17483032716426705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43804100124995826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0984244575236548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6183019252517081, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38523615049357973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7595437945583068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7236561752373492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1763246097763309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43413549006059116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8881283983351409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37848787882907686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4380128540120245, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6839745040991758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5397111190897794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7074003820396189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2579916570154557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9209874836236218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.722331762513376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19712145866551434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9028713888736186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49109807516070814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2838980938888651, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11114297601193868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9600123626909529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9128021931111387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7699045652646044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7271068348836145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4575713722646071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07799077530753729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3173153593414546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20061955713455237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9966089245202421, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26980734961482145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.534734567397882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49034859239109885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9752177243932627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13889299823694734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17824527147801317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38431159594561626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10848446056096095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5278781125825804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6048716789744304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9149912974303427, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8100384549529149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5489294184188862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6165735248619053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.621112401660536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19255503145744335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09737345615837434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7459622827165282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06014544505261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8431532126783614, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9082741428993732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5923474983766657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26473804756939256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9685692916297812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5354040602831651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08892133305150085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.514201511196511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17441558562727133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37470260683542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26422550774005527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25553009421253225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5896982110915459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8006077759364372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40335961515058183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7351119463633271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2860362019421685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08369909828976296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.64481272852317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.701585182163136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10161590068383997, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7625396888115694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27152263721796044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9243120100716378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14109004287776705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17487344702559815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3485822249997841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09109956371926864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2286971903274293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7983013803407928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15268989321192028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7603975251077357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12362863806070767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5815198520997278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.924562902338887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2092479270160692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6640767375833523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2758072710730157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7247260068221248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30624944193517245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7393879269819916, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3350120248355555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5414590417737826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03327838239347569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8862708108488866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6681385438046932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9283771156904375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7707239363933205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4161730532307244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3884993073641969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06789866013908763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1924822731622977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07558924028434477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39021921063255127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19338759455634102, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7016956873117717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8954456389813146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08941636276717047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7528270962788017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9708694232864092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2708247782725963, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397190452814844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7407462409260241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5091431827811752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9116378053767507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.027093318532198873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8925119242450712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7939398356758984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.633356543078953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19181109460273493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06324932295170882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7824915786574091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6434361344543087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8101295583848458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3847049790377679, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5275134725859894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09391536576866666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964191774169482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5545043971811123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6860705898655994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12320601422211497, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.010999149249018902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6201737907141602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202855595961906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4299371222831909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763844210858455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9495376657428911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6175576607139208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6276795707821237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46118775701340464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5737924903452636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9478037224473548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5971422582981145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.980855342818749, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6638412945130479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3349506574042149, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7759099347945975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4565497333256314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31946378976248324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9905845129777304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2572627789859543, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38524496532589336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9951402004489065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702297535579687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11912870007131815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48374672093975724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16793193862124522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0867657775534787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8761362602323917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5771983329957098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7180877318067489, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1560432795139226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05577234951672283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8817919017433751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6036501594521944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8599335246908146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7564785965302183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7257100328623305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6587950267914071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3817675785653478, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8233918734325267, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9598219997949378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17360307493830707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11931844880972409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1613512949186655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36814002314945093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2854930050528328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6450066151935374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4022853696822042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.747100874450509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22555637891724745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18078825995603132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21638499617450413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9683699233151619, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18094009285654522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43363620731186225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.015020554090500626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5027212279065318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9126990464473326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6039450889138724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7314608659411559, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958284596022427, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9438111357767167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4292790183599613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5398540246087462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7444826580264137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37342076151061954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5467956150845856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2294339942037562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6982915381574444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5965142157649184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8129785929290834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4173615098896357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6718783852424097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723965993912165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073281185857567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10262305822427087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8491879620241358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4430783159246656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7596150445553522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4488682674028728, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7141771304287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.056790834275203705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17760050189246934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26345826022280905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7666682938363911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6277131698814644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.756145072352407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4961345845221967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6825966830845276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18707984007884915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7587053601648204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7444305174943959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6459063337902029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7218181723085453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13676024498882278, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2559829681983341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42505663094636237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05749183593270302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29301917123898713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9677506741100812, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38656572495425423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04932674365086642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1332763082563957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22058063754669432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09919804891622075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10523539675235916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7632570920626163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27569282623426994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9255100031290155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15503293926959683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12724410385301055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5592844024374866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8329869351586277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3351869372393492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9016407747386312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0028839455760967247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15299059026369766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41490587124386913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1208147594086797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6220283612368085, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38120588954017487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.811446258257156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03169422129686761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10494255354152937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.588911266998329, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2921766931587517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9727539093712354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38813675155218896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16675216756190037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45545193151543883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40325601271189604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2735162821574193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3087203913232812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19889077446687575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9036030042584702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26392940762837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3277145855181578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7188805536353711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5011621828284236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8979644670163143, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.551210366457215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07220605535587343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1813053140962142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5238935247025305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1163980605994388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14982562871404892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9037812495399051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12272263397622307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7173620928615474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21911480049289067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.602769836285894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08172960088830927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.840899448481486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29363222003744904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003376831686186188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5710310019174216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3384710311695063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3295342567374757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2730752222774766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4095680085948443, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5495780387115479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12200984200619724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7523306192649093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11716444594771613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.393993997552212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9066983335867302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13924320415567326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2965874344794093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16806268525902013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07438563102956852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8663297397288694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6628199981030924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31916133657909374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6337405860801264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24900197981364425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21671053898440973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36618783372934804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8799360485659331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39158337397878196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36693906243670193, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29029271909531484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5000372941409299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37740350966891323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30578544206157154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4344276734254764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5485280498760481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.874635904236176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5274425986490163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7689611079155065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36092662562325994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4089246012510259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5918296691159284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08147511169907506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079863039420384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8311476339730384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8518765915996722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7726651675472389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14628033251145034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2744055888648822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6007722328298251, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9156079722709911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7872046894652263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5200266123208357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7529002631405697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7617131591169546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.871747730615438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3468631974050056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2584740260899472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9145179078274577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11492781667528273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9038798477231593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3945965469373871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9051582675563274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8969611107983462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48664330286875623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4003624097075269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0157597657093711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6419137483480455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9928064239112802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3770334520347638, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2328549636637407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7613343046917604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.363017627487737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3353629645712515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39499657205338834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.658125519359767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35226208146264915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2173893237257003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055259844007725434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3716357352984341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4290288415953045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34565436366840974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5345714432867599, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7614658213543013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9058884999636225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.541207371574201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17940798548409398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16498937049264706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5396094658397068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8931595700581645, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6180490933977805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44633498419769513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3807594808685495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12139623098680685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3531177945410544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4332142316186265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7477131826722905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.796118549886204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9738682709281419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579140369148438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10204880675893979, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32060224057403053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24868202605623924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.025035117636195814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3540875825623402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2910935693824266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7366648420921424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7547405776587222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08325307080306121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204887632642862, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6199219070679041, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.043407824387946325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014963293603031502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5167874272918047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3222613812208175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32459677127928344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7114845887533372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5291787008713773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6868289898577746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7514709849142212, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5049624163364834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.803522776405613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9162164279001301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.031706227996621816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7345817844640741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4012810867277108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7691389852537385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27267305097843364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9691046973685185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5108213791553515, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5669609836270835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4940945082219115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4788083079049825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39498620073379676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6068610122198921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19472591078528922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7388122949092406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23841623373330623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9255631807021769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2022205440149054, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.814450255631606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7536620298076229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8991814756255037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9910136055759191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7542233406756911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9855106942871628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6075450432754035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7951749012904041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.942132398498807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4240941257492241, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8606146826385439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8829099790441841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.950693640120662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.054445563844483846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8038266198509842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49303464985048184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6725524198534356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6542484129016453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39781626702603945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9897502059131638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7940974450963085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.598182952697649, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5642199409393973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27159265186963566, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3227974144710597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6805084949749478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8869622983543732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.020385921103778237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48296122801211006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2794668255896817, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44058215314513816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3781955362552729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7964371935550931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20653877402426102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1912394036493239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8245651842055155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7297288761250522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.570276665338425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9888120492683279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6755807545922543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.948324060256071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4320235247244182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34109585689298405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1449453400132319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5834518504267643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7581297612190596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6134403007982028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3770439451239451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.682553131279342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5885335915798662, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.936944515126896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4798881153745902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8486390969101285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3290243268288491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8105084407153964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5062285034088949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887595134246765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47730906950107443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.514358617739878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6995624013423882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9348069546612805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8012318413608777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46361335955167915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8834785393001237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6530053624023604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20186270239460846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5315435684110359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4019729622641466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7547240069540304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6215007621810769, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49439558933878125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5262703372191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5420513745262259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198094198791264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7785606013837569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01419333464413608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7966438311944894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5722602913063446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6524957866704721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9232634879612556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27444853787297663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.043627080066382495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8983120780931968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.589169846273472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7177625650558883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11457168709068344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06495778677031372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8676713793583872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9708880898566516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5647408004227845, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9465040679978736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.479639822702413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18070503174846242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23424958542428254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9490272575192427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2959542302949334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.020853920350985433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49859656192371316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8731767612253964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062108209477169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19728995476429634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6106234362658514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2919094901529258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.592767053761674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.742535471053793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6100544253354945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23454567806171078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2255769508194141, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0035600093076180173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5157681379941428, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6257528737511526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6182606360135585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.547382001302992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17852143934133546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7372980821193567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07197894204370225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8097297367802625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9640812032368473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.020786166175971843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11810375010548047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7032126562565799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.052172979122683705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22650117386761925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19688543919165524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488051769709569, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8886302743742538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2299577184874182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7685271089930339, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9757804183326146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08346314022285228, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5122972434746138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5986292358203644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48910848857641676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8330868248752932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9877876274468405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8873782158055141, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32086766771127806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6854239580322761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12277639546466745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37917397368770067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10338573605424739, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6643872692264505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0783912468418615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2859856290710727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6905139464361005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9022335043936949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32507894637052237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24929327090741915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34117741761900167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5300178939876954, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06046294706606381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.972280862036593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18048932742230384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5473358912486863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7516812091362699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8001348092179514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5818184033095537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12906595233451768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08943200500770421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9269097718445365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6672959424536509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5000527543317512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.421446963193554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7526294424605664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.017885788543331005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3598509717069627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8465458177948166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8329084891080996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44897526118783015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9266934411487804, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2817058036234019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1557838340585056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3321996050218623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1454559908380726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11061880172405791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02490100536600126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8630585513039095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35346854953969187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23261932010781816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6104499274846014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6202340262411117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6308721281163678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07805151272441524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2603075950854141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4793137948471897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35930690843813196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4875511929195182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7750237605221935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.909547187792326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3936264632399744, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4038516445398026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37098453908918594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20658438396509404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14028752702096958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7461421278647493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0009224985484572734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6838457883304729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25573535063781394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3550570203901069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4499802652711453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11478420650816257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39732085037229425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7131503406599984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09082733597207682, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4370060723022129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21925958760869313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4020025280051249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01874951016616988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11814965319930781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5928423481021976, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6515000025858544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1584927400945484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8259844594414247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.803604920082811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25042991472407894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7738262386288504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23530384198353427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5743158992100497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4735389806918493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7194711106447327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9955376530207343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12846693303210066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7977920898302526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.000823285742908908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8171223027462229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.768057183327836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1360805405109864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8815456976854075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4600107484877147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7128901878875438, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2310094403121381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5259498531288029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4894906357991742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7576328867472186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.931236300338967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41548001494588727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15693920927707694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3899703409449389, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9982744848851208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7376686102811183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8394591401863993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25180261873131426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6309038689901671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.046999188532496294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.028862875284148215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6254288464546804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46831168752875096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40920717588005084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8862509222985815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3847852986639435, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6595454904197193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.020315931589214298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5044670690343829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38240206489531814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02359439107257133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9722066050411984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1624443553701529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8079086221068821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31759439758783325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0077421132202486476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7643006223774331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7974728847840427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22693979496660388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1039085061062941, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9504594937306561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.476070927903707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6022543158973532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43534277454119197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.791980971097507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2648191552138526, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49838282687156066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4328680937207785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09880171195594234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7908500575892219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0764758721328187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8063890597440089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1567237664832093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5362026618965607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5448351005767342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6930963921964797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9445747058635243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31035349966568093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5456236619100179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28634047120341766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9821289274709095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6310466343031624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5701628175332694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.034066367349367965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5370165894791068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7084306727969969, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7531686652673124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07872301607988752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09312080948266921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12208254944406871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5327176685726294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23924947354514647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.626375257257006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7353430373444081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6585213753472756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29511676352929705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9998833355587573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4649124754028231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15047068500180627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32691142989884625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.01472022072224255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6195617346051756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.854322785205959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3200216616207281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7491262708832951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4455109935522008, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8503315486564373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6966555624546846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36785288095223967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8080323877591855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4133266282411532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8222008010833406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3253458175213835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5579401567148488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1791423658031217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3147623503122665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07334752584575921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19763135541721621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25956371847936865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1920625943792067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1789198616593337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2148498339604039, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31782373774432915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8508560922231856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28224493320006583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7205597429198536, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11329804696070633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5856209586175616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6318356431453855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6306468853229183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29103334287805693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12579887794787337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4184727867704199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32546859949881424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5149388877165568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9746520543864567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5294789445832424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5701240645178427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2562336711028548, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16282669204351174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19636585222632608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20961733832501017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5141801325830513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44445879308266534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7983796485413337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8759392550144383, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06744046939211845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.00455318234848523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12029333550213828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08598344343553288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6580032087099403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4429517243983565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6961334782599791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5499891798455447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5488829115611065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48487375268697686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5622531000104269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6262747206609653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2581506119813717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7565779399202193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5086231441840732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22042588980592326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.46259551839540514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46269440412866936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15400595716428422, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11247088762864865, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6650443235271029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9786649969106263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46032182759512774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13336717506369733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7132926579415355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2686959676239087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.031857112366912466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19588859269398107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15135711394683415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12126483823593426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5312513629378621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2102787764074978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21445310316554833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6110485284257026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2962685413118078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17050115815494893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4196130798290689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6504413279458194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.538361116046222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958781595043008, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7130244131967751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37479964788947706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6715272507714607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8367303872605842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5635951762542737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4559011797691739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638096875001066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7534499441722515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8604849260976666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9606515312544528, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16588469741726097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20264332240330818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3095053857972918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46128350500016424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4404510044268364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5403188781936634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7896546765244217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7036707102169979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.73791332829564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5981198180043112, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42610745698549923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9893369403837595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.866164545436009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5838486316995286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6207261804975064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8639964601345542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38309466272832315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7015263876653568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.057942985384047185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09559639574828638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2703840419485273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8357319935365175, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7877842697108861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18679992317338545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8352049975297238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24777323009713204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8311210955395938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8735513347786164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2942041373921185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5813978829392903, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9895699683114478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4426628786594602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8639806699728885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18323014940409532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.220142393050637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21832405731078186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5081856209880795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2458408481374892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6247371870810257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6162645786785452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7917842493568419, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9301786662271017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8944397623407436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.00805332350482102, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10923009225289015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11614014094230352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2115645679116538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6901993773587813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21115677540204003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3588414969854121, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41470804812061135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49763539453893113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8367471463503531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7362238125866458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8915735054820288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8571211152408194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7791128545015644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.540587899745584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4413103386822721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48531866760626796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11462729737273514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33188793351806267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7234333128912722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4627001341853587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.012066639336167029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312282672767933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8194444767728195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1782488139846583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24804214034571737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8487743962711711, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5577011817470614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3478206138276565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8343931294167339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02692260908557187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6116515461352308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3243075581451669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7384494569889832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12270685885017918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5880758986606673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15957537868648397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5876226330779961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4299551438611575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5155749549901976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7844995988219123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28267850621113677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49605815210560444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7685994712142485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13518695013765192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32671367600608336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5120524692989781, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.747704838644685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37741378558424166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9501244956545156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.889690673144526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5754850007190209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7763426025486899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2692059509964646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7956722966193006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7256599992089479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3841611315305953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692471915043916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24071515339931215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7845701321917495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5562637013984109, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6788510344309029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6468950506572044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6448871752986356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.746433313257977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2387335085843758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12215764986765953, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2865792710086916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4224835467847996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7970890272935092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40671496701253584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9783251489441298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9424306341702049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47820680000242266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30118558993297073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2936469424190904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5673043615061804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1777149127013944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3525954456012772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.591344885620982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24707368972550925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29841404850693554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2070027423606995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2537785703857136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3551518797466462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35067383037732514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6172039056518157, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.022595203651350815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06607147662917034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6607647957992864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6909469438991227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4794873203867549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5816445025147929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27442863536790085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42619775322367603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6164338551775099, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7234728553885319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8779003699752594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44537236648479905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45797680870325275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45572503167526146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3901582114060982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2551696841654547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2277970943097527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5651704021383241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1158161242236333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6046380571635388, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24152202453113958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5688525693391282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2996794099281004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4453694628971592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5844461774554917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15953862991775236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8191135870650803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7286670449121591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9866892085331092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21445058670820272, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22313051686859842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1692955269801597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8065998023025789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19068599835533995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7720798269276485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8867222881081429, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8681114100159826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.178530407367417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7964006277350648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9130684623314993, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.823043300805532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8888198684771709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9858068972782477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.343387540919011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.428879384685775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37575746110248653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4716013241759649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.495533508475692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4629555082235479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.909826257205921, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7336526271228561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8575853775475606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3487781588250787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39958104729869715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27655820906848994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37847518424800497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13032860924957923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39647238729486256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7745169674004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7953253509553757, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38590547585929813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8289200086701562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2074306779852393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18296159619178542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5031197732668431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3601754212916297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4305827758028975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04557577070598451, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48361151217940157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7903572238914376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06924604282645141, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4100332991370519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7288432742981819, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21934047132097212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15609119859403764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5531421871613049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2519782147334959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23398012704416948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7477638756511362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5632193629784703, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24793200824993744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6515437307293881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49269811676939934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6030618190848895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.945745134410751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.736902693085965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8713814893075518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03711128327493807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1799234229680282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6059993394016232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.920576033910953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09500439341148925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6791677700405256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8707899421214547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22820844859561706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7990632333619831, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0805281777364859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6739668406366905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8727305815969544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16645703904733566, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36157661780231876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9444049050361187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00825094935666848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7175455236227257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18450411030677416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21247812180290926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17235196746498627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49262511482396354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7345840559045931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8947543645692229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9330117212289109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9816019094907849, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1946775457395673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49165375071579076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6926361066304809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06842779167872992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8401460306326989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.044199670901362564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8178213810520629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.006951687716469701, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8905004997662536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7932855652688697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5797294254500582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010480589093909476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.038261322064590875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12783050778710825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7421622998038149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.054752114774723415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9148449991065268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14812996582752525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5925182370644699, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27747311105020334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4970197638520497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09005548921791329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.329729177628046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10480258870431203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5214555503634501, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26736103353232066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34328728631086003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.743657465312658, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29941140904030084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23018496015931533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5859944440399123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2392401049279611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14099319391949772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.822237055540501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3174256497296679, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9979806827985203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9370016556243417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2668965159170873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.90056106585895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3108552949840995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9916412850891969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8646818415512223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6401606308382404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23286330262503663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08459966873724967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7942292053633226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6920671220685712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9706421482879282, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013378193239748093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8920085428728242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8769874002988991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6004368684893668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7807073494112267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1578500972939214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2734140071049669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.60818240542092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48599180010455845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5954609173310645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6152663708452693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6502046642844235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19219554980086162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5255011613627083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7669490886768386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5870045346030563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31077169249975767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8535973172667655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30578794781383944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4120088096939414, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4007525046168898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2858036946144975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6497753789100098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5695653122706039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2051441008497501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1589679842097218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9160847966483956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1114296423225909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8451984388846447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2036657425736812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.829530298432515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4534595987283785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3954100385737034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7155139671880135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31185344689074435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5541007755378327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25082956631240894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6202167083004764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19911960288563524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4360250871325182, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7467670473138821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38658133382528614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12481662968408846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.747258410906259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45056615002076805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08606416511067394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6503526887689586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10150510488709208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8591894575639041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20229295282155735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40136191270037314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.592087233180925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5938204111911924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32782201147522616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.008043239954683923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9227730137258419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2072420527089287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8617061948182951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6560902279259047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1677011178613983, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5396771127868141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41063442579241216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10715934274375383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15108336637626496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2942167360620018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33714322742390523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43866778857743416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.310789132332274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4219228690103316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4666612928206402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9754353684572787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.054271220722966085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9545584336292943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4522247181031611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5252281978168909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07618809014016259, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29694417308016297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43259479866143047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25675262907523577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6814345644508595, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7173954979240547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7400073116175467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9807923501803189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5581942591699312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467926885997017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04897641516484086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3211260447326374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5614255755010675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09117628542198797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9314584086058673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1468831073121173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11344042249896424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36857097805777905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7292782341209176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13258928203889964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38351675732951174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4456542942184676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6992249129057795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0009707849436226823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38441929037895717, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9901569483427215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7204106910310129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10710942610118734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2666865195691146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5572308642370063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12149950868373449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8629024988481315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6066429225744654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0675198040523326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6693094997812665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9784263665962911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13841861129018085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9688859172384869, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3051050944687066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.110023697327577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4497394574988278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47616123449369163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7553081537756123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.221615757979849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42869897174287863, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2642774353295352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5996230289494024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3953153113237051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7569011755933455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3094901596223385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5801462652132232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40117938864630176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9231039844356197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6865544945881428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4830635072197156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9619637327890953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8903927293170455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2172244915367556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7415544584824483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5388561554062867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47892713623352035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.74080770186648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8701068579095923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05381855864214691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8757406303458044, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3084860120275803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7560087344946114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25436049601258093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26966489171650787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13311706692647296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6309502245764336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2909884447272457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2058377470916355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04849294010930638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9405017796921917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09605041361964495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46635878225875316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23341551037279906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5011582900986393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.400885450353599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9043228523595523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3068375320797636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.014848644936562128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5734164832421602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9782574136090403, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7372462935488846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8808457562460876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.533027913764871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5297455274090004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8565582561899312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8567328811398105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4192386399167729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15956170969985695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7024148001922665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9225286239106354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7724036201540394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7103376494279809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41154967602936265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8679329763764341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9725524629973232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40199463635401433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3881076382604436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16896568309771887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9104254148338993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15676038019721972, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5996851994483721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7609171900125291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6828168547324609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41010187783056207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8528044870862102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8215954779251764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9670407354717616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5161684228477514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.010711260248970511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9746324332837424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8136695756718197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26568494029463907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3922493635816897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03708288871413323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.544394086771633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9014061244214908, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1413830842589323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.027527811515806855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5775875183024006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22413527086176432, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9700403121269028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4190521347083933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19953678455286972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7796303999518763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4136900818242881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5397713668712028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6893708934957015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19915727777719594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47188550266448925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14490109427628517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40129356740392486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9229802256076456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8826847828464996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2472060383569421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4540722487090014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8973489637423886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5765716697357592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9692272275085958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5500183044363884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1416927528506835, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5375943668261607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0924028580223224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41091161759811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.553297134293099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9157466736265829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5380763245936095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48836254539407653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8150288438306261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23300500509341826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9807374357557674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5923174662504509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14130035208643577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7325233623888296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22983864316301372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11257069827933108, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39114962062126746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.482279826894467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10207581707290392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02470886714470688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12211391218884837, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.424612328731647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8849274592130396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4084209011813946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36733465622832195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05357995173626584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12232562612913433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.025853511725928202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7502102582883097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02792582094784657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6369985701060468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1710190027580354, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08050641770008848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9488818564759087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8690578789455954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30936682089089995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3635754448552826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.009718242818320677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23041523592822433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6269362598569568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3030364239490091, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19867184910235647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25723117081627267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.424585770802244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3314851908102785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16143305346386239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34735864876074896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0436692945569912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8596441107448918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8565900427867497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37910930443919133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8215466628683272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5752331878927426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8948765316971343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07735988786087455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7696862461033989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4588127915388407, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0688113575773297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3065614486334458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5232567485459951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.480677319647854, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2895959840985345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9721840497505871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7963057848137081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6420140300553352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013291044389435847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9411942140564182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5717423607740455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9970379918954806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37264420127125963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04062081240329962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.033100508696507935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004036753992380904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7414547129899931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.022139913759121388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5355062013842986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5776925022394468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14566289942083332, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2582570784756275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1549944535971559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.034213704082730834, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9168797357561165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9614773668429171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5722693801981786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4343300798925782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16313342622204785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22466008334417364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17006451920273347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5660599661355132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31444332329265245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3494515771244535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08115176804681257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8803857562972426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8086940154354478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3768493085719937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7625423001665972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8698204789861288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1707093019152417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10142057451103215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6740246608622078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9242541575051126, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41656839231566845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7391563325305974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9327726338092381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7698029249703846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7550715019577483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9591899027215824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8307385820870969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9976621449583587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556019613841125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16080663233416415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.714147006924976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8616405082198078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8863331238193486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5424271220052437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2882667448418108, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6901896008989457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8514328668849485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38038857249292923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30408961449226335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20862487507608374, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14582727887288005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6538337421631606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22124008013281227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48869833484337377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6262504553292989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17582468428411446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.002762569967972528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427270860846342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17477378035792168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6695625382408816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.45456546412363186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.382006696771777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2668573545727697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7580236593737073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28100117331432517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.008604011402058909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.966634315942454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43213876825368414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9737194373867477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.871593664666138, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8466693848969407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09584884425184437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6928491806623343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21073633683080417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015930645150511902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43742310356136294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9187342027826628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9370292279869537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4815201845657038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.819188863118756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7226440280120854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4970127949856191, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5314694849280626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7396113537570237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5578998112420792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9926690479168705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6244226188781572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6288624715452966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8492531061114825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45125185135515067, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8862479124421718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9523565105422143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8376100523823029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.041444345851615605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7201991232822798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47825872211861986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7661817231335357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5127851418015925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.69551781685175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9441421702114341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9950540470416569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37124918930187745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5878665455742036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25696010901769806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19867019950731724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5200552064978785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9629212396866471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6594870643762949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7645118957437551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10864806030189578, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8400822733495494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9809939224597248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6014098491771305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37371988403399103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9787841889013353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9671778870846506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9556262177784505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5946711493134409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9642440523815159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08833171711634424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5045501244856265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27045029233298923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7598946414203551, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6414846579501463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05481244466845703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18273596407298154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574958084448151, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03839151279075903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16386651069738156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7565060484018113, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6041274773629435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625917486775156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23997954067222227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2256455019937793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18957911484531986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03517405060955703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14404326611154095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7262724398734526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2731363895717651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4831613726138071, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20053594651171935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6234732404106251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.891525586734776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2347238316831144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24801237027832213, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1506647463155122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9701167278680944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8094638259923943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.013880821265300769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9524037483190229, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36768690430027795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36792729456747364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7546360911991741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27780966924591377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7326956375067879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.723237033723783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10177409954512573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.839071425845271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768173521033563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32021686624350565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35536576697145894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12177324858961946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5091214770724777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.001614509926004759, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15475423380798392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27162719731627605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7240594146867343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.006214229703769503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8167488471845106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4202573342727365, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.751872094508443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1202733967745171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.026313091481898088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22713928962073715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4127849470669278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2911047709908874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18186578528150044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46197667495658457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44423069005767846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10674119534417392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.364129540573533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9130547386530157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.470819956392593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6039297055549782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05789141455772251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3168163662510508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36477164794782224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6834171207864139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23286941683110407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7582780854462463, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46891409077537705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16243568186719615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.035053161788237475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020141410827107187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6480512791339019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14915735539726582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9626642074281562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7070251850793849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4440577767829077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8258721398813786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8592487614603395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.050009332414926666, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13562698452773336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06919450488547141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24530450118699165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7619790385258571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07107200527606161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23649612698766354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5801475451744289, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4339944777408997, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7652861935209496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44881794952468557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08397555781142763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33733473991374296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4108576129403856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12747373576296117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13631190047082464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9852957667547324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.450719831328636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40107931480964454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4322683957773086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25631106797629566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15735742170788702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5465517681729815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7364260224339871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8138789966787179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8537777323319131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29392564967815393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.713897594611927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3067292710594747, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7379944353115888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03693996984231185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20284477554101854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9892403378889321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2726398925337512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.88888477127954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8512552605814181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4204116466012542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681307207904807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16938566981523384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14730964966933402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4403358144452778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07658849806361157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5183052461417648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26870027204655345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9429933144216305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22735012016111167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5153079897068189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7281019760880907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7654030934252793, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26963602901239425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4898835072780683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48889790123919163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3214706854745428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37729573501531655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31545251099374516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12184045599894477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6703428789236228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14313011876146486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48778352985567497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3518141565366304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5411172359834886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.063618672807221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6056325778340987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03399504826834843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22570729210700047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.857788003106448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44600038708372214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6734647046350082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6459315963424839, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8720686131368567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7747231418656981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27984625656226103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4477793362648783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3374068902863545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33546317931403236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29508833519946753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9322638206740415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39015677134492166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23927556513394377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7907354131082733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.889504819344415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7770701979661565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8562615980712549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32352192742687214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3832336278602664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.021928355654854625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9281997505628983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7500694332114004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5863926964658035, enabled: true}
species:
  - id: 0
    best_fitness: 7.906902983806656
    last_improved: 78
    created: 0
    members: [9900, 9901, 9902, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9933, 9934, 9935, 9936, 9937, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9966, 9967, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9863
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5683494829813447, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3499083573551902, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7222480666995965, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.397321077851867, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9497152876179233, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.48365183726683436, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6304251178110141, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7822992388499563, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.25406467178414593, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7274854273073699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.39592850356864373, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2636992362885644, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3315772114072413, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.34702755592624634, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8165956002116856, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6681435208000841, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5816482190015193, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7494014510643265, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.042722318172184526, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.14718961760548543, enabled: true}
  - id: 1
    best_fitness: 8.681389051766828
    last_improved: 49
    created: 0
    members: [9903, 9932, 9938, 9950, 9968, 9978, 9999]
    representative:
      id: 9821
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9291802068903978, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8638588587938423, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.15867517513474483, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7422649401787982, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.11169591207117935, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2336764859068754, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.34935666949714084, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9628359214609306, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9109526885476444, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.544039721126621, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7047005522151886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2558998902941412, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7498984918990601, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.021586225795318548, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2767033401448289, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.928241477535835, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7955736068580017, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7206069080347148, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3825429744245237, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.793191185492294, enabled: true}
  - id: 58
    best_fitness: 1.5373578117007047
    last_improved: 91
    created: 83
    members: [9965]
    representative:
      id: 9880
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.639929694787414, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5176136767242467, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4408140612625404, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3683063988715085, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.38833844063957, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7836698958912818, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6940744670312538, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7619700631453663, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8517606072970372, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6454843133667467, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8357819635996402, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29174739102391345, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3424690963100645, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9579982864698708, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.42767504666814316, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2780753151015931, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6262706191788345, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.97324222608117, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12781598486207568, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4276552737864836, enabled: true}
  - id: 72
    best_fitness: 5.527645925853632e-203
    last_improved: 98
    created: 98
    members: [9987]
    representative:
      id: 9847
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8798313905034854, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9956568323698842, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.712041072161095, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4219594824449169, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3169739370755371, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.678007666865128, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7008232962451941, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.17822230452063037, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3812275898328026, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9138710041990725, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.008461709027339559, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4943151724879977, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2737637477121677, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8404805647290765, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.02766360407275492, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5979634685356967, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8653886579227366, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7525124968989312, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2212633707413456, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6735014129114714, enabled: true}
  - id: 73
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9989]
    representative:
      id: 9989
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8466693848969407, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.09584884425184437, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6928491806623343, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.21073633683080417, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.015930645150511902, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.43742310356136294, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9187342027826628, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9370292279869537, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4815201845657038, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.819188863118756, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7226440280120854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4970127949856191, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5314694849280626, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7396113537570237, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5578998112420792, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9926690479168705, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6244226188781572, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6288624715452966, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8492531061114825, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.45125185135515067, enabled: true}
champion:
  fitness: 8.681389051766828
  generation: 49
  genome:
    id: 4943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3053860766594767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6662163274109647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2329997982379266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9714450896494002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6093678230973902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7541731065726032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1707808635347361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8588124379796123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2041305295940663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.025733448499205336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29903033371478305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4322237303576224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42087613269817203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11292029036706386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8200571367378531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5824088495774549, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.562506058531576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7798526264039967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03259052445595745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8745358518564474, enabled: true}
history:
  - [0, 0.8900959477733664, 0.00908138530807356, 0.0885547358207041, 0, 80, 2, 6, 20, 0]
  - [1, 2.3033935967488324, 0.023403571984693224, 0.2291609716455464, 0, 198, 4, 6, 20, 0]
  - [2, 1.4748327344289487, 0.01488549888125217, 0.14673378541763893, 0, 239, 3, 6, 20, 0]
  - [3, 0.08603798056602485, 0.0010670866027390309, 0.008717284266126918, 0, 386, 4, 6, 20, 0]
  - [4, 0.0042367140192661416, 4.544184901403413e-05, 0.0004218723346551259, 0, 425, 3, 6, 20, 0]
  - [5, 0.2537832349494943, 0.004313998898870345, 0.029433314424278576, 0, 569, 5, 6, 20, 0]
  - [6, 0.5820041108644742, 0.0093648470495864, 0.06659671628202088, 0, 676, 4, 6, 20, 0]
  - [7, 0.16288118942539104, 0.002804455738768719, 0.019451935007689734, 0, 721, 3, 6, 20, 0]
  - [8, 2.561961519565016, 0.03066053957663303, 0.2569337740054953, 0, 896, 3, 6, 20, 0]
  - [9, 2.7225132911653267, 0.03705287794758401, 0.28650198946122335, 0, 912, 4, 6, 20, 0]
  - [10, 1.2108131480986073, 0.018054982986131795, 0.13312741261601052, 0, 1084, 4, 6, 20, 0]
  - [11, 3.253037933444868, 0.0325344857539101, 0.32367277596188326, 0, 1134, 2, 6, 20, 0]
  - [12, 1.2081778559635192, 0.012268698694003792, 0.1202007344829236, 0, 1239, 4, 6, 20, 0]
  - [13, 1.4323547765933584, 0.014335072682035186, 0.14251637714148072, 0, 1315, 2, 6, 20, 0]
  - [14, 1.0393523309934447, 0.012177717020101522, 0.10450221959919667, 0, 1429, 4, 6, 20, 0]
  - [15, 0.3034939786894797, 0.006586377011935391, 0.038023217972961695, 0, 1536, 6, 6, 20, 0]
  - [16, 0.19116579054693927, 0.0020376600707979627, 0.019048794439054974, 0, 1687, 3, 6, 20, 0]
  - [17, 0.16263360537530777, 0.001760261057504401, 0.016215061913960632, 0, 1720, 4, 6, 20, 0]
  - [18, 0.45212137542054787, 0.005170027532568677, 0.04525369535768052, 0, 1893, 5, 6, 20, 0]
  - [19, 0.7592371007483197, 0.00913991564504589, 0.07598710451427458, 0, 1914, 4, 6, 20, 0]
  - [20, 1.0698121284582507, 0.013416001618427013, 0.10833921638237794, 0, 2054, 4, 6, 20, 0]
  - [21, 0.005658346661031032, 7.243582025696403e-05, 0.0005829896617176295, 0, 2168, 4, 6, 20, 0]
  - [22, 3.7822676688044012, 0.044463940458222335, 0.37980911039010307, 0, 2294, 3, 6, 20, 0]
  - [23, 2.373819140934647, 0.05984385375374531, 0.3469767481281891, 0, 2378, 4, 6, 20, 0]
  - [24, 0.3609239396261282, 0.003661634518219964, 0.03590735017574813, 0, 2400, 5, 6, 20, 0]
  - [25, 0.4311502365955085, 0.008630787271868912, 0.05350288837901456, 0, 2542, 5, 6, 20, 0]
  - [26, 0.8098154000889461, 0.02170107930769096, 0.11410875698758613, 0, 2613, 5, 6, 20, 0]
  - [27, 0.03357757993703768, 0.0006954839824260599, 0.004624502605292743, 0, 2743, 5, 6, 20, 0]
  - [28, 2.633319868250231, 0.030791026603006283, 0.2634019332282652, 0, 2819, 5, 6, 20, 0]
  - [29, 6.003762209463172, 0.1729766755033043, 0.8657292471118069, 0, 2992, 4, 6, 20, 0]
  - [30, 0.0013124857623777186, 2.2450501933228847e-05, 0.00015918260635342343, 0, 3073, 4, 6, 20, 0]
  - [31, 0.02420510857739319, 0.0004146190745273248, 0.0029396070790335387, 0, 3110, 4, 6, 20, 0]
  - [32, 5.040041604201788, 0.05047547239865941, 0.5014706508011844, 0, 3249, 4, 6, 20, 0]
  - [33, 0.0189180351423986, 0.00019181709330237616, 0.0018822204775531173, 0, 3319, 5, 6, 20, 0]
  - [34, 1.5069751100076785, 0.015395321358613476, 0.14994333650821537, 0, 3496, 3, 6, 20, 0]
  - [35, 0.3452029902149576, 0.0035688264754323755, 0.03434384545594999, 0, 3553, 4, 6, 20, 0]
  - [36, 0.5820024315592062, 0.010217674489256258, 0.06209423483508397, 0, 3676, 6, 6, 20, 0]
  - [37, 2.2296469418774256, 0.023383426240642567, 0.22200096831181715, 0, 3748, 3, 6, 20, 0]
  - [38, 7.329504598857932, 0.07429385157401389, 0.7292141898898754, 0, 3819, 4, 6, 20, 0]
  - [39, 0.13340238613728386, 0.001382005535565379, 0.013272454492782342, 0, 3916, 4, 6, 20, 0]
  - [40, 2.200707171338541, 0.025280848425759027, 0.22014935962758306, 0, 4055, 4, 6, 20, 0]
  - [41, 1.234641914232571, 0.025726504852728507, 0.15147343133511626, 0, 4192, 5, 6, 20, 0]
  - [42, 0.001242004238355382, 1.9979151550122877e-05, 0.00014380376179237144, 0, 4245, 6, 6, 20, 0]
  - [43, 0.20661121559669363, 0.0032818174943044414, 0.023149943540881405, 0, 4322, 2, 6, 20, 0]
  - [44, 2.956860687711664, 0.03033045703402153, 0.2941900410563662, 0, 4470, 5, 6, 20, 0]
  - [45, 1.1118608606204874, 0.02318764897280265, 0.15337340409735709, 0, 4546, 6, 6, 20, 0]
  - [46, 0.9366562803258194, 0.00995837816446694, 0.0932946633869272, 0, 4672, 4, 6, 20, 0]
  - [47, 2.0934768577675484, 0.032779576612410384, 0.23811668462401372, 0, 4710, 4, 6, 20, 0]
  - [48, 6.62834576304482, 0.09557614749218313, 0.7178204777685712, 0, 4871, 3, 6, 20, 0]
  - [49, 8.681389051766828, 0.11915773175843189, 0.9068510727840459, 0, 4943, 5, 6, 20, 0]
  - [50, 0.6056562956385017, 0.009906576870827669, 0.06905778097534869, 0, 5083, 5, 6, 20, 0]
  - [51, 1.3446546732635345, 0.014288139742090682, 0.13384744266305154, 0, 5179, 5, 6, 20, 0]
  - [52, 0.7110434309686908, 0.01511839953143901, 0.09839258261709258, 0, 5299, 4, 6, 20, 0]
  - [53, 0.06629081264210768, 0.0010951324126234666, 0.007732848861985859, 0, 5365, 5, 6, 20, 0]
  - [54, 0.8864812552757688, 0.01126706035551323, 0.0910575234197096, 0, 5492, 5, 6, 20, 0]
  - [55, 1.7306925189154174e-05, 3.1034162385909043e-07, 1.916340664101693e-06, 0, 5556, 5, 6, 20, 0]
  - [56, 1.554556197205459, 0.016495730876473616, 0.15484437298526646, 0, 5606, 5, 6, 20, 0]
  - [57, 3.370544855205419, 0.03553693098618695, 0.33567550052699296, 0, 5746, 5, 6, 20, 0]
  - [58, 0.05635234683275827, 0.0007242150101151912, 0.005658867102561515, 0, 5839, 6, 6, 20, 0]
  - [59, 0.3697844429269994, 0.003824524235578314, 0.036792676794975464, 0, 5987, 4, 6, 20, 0]
  - [60, 3.0531006268789223, 0.06823239534054024, 0.4304192393622744, 0, 6078, 5, 6, 20, 0]
  - [61, 0.04841322993457956, 0.00048505898017810114, 0.004816971246174279, 0, 6111, 5, 6, 20, 0]
  - [62, 7.202427502052899, 0.08400509798653426, 0.7208693028474809, 0, 6217, 4, 6, 20, 0]
  - [63, 0.4432307224926193, 0.0044404571756581105, 0.04410011675615213, 0, 6304, 5, 6, 20, 0]
  - [64, 0.02271531856146987, 0.00038735391973142454, 0.0026302717437279416, 0, 6482, 3, 6, 20, 0]
  - [65, 0.002912389051588279, 2.912738125033081e-05, 0.00028977870175121706, 0, 6578, 4, 6, 20, 0]
  - [66, 0.45570527534605065, 0.005430178858886359, 0.04603790270706669, 0, 6602, 3, 6, 20, 0]
  - [67, 0.3474515476723853, 0.006695447810526191, 0.04630224104544834, 0, 6726, 4, 6, 20, 0]
  - [68, 4.234381916739517, 0.04237335446553457, 0.42131276948661095, 0, 6819, 4, 6, 20, 0]
  - [69, 0.573694045573285, 0.0073549156976537135, 0.05839310090074974, 0, 6906, 4, 6, 20, 0]
  - [70, 0.2165955416436372, 0.002742191426312189, 0.022162022875182763, 0, 7097, 7, 6, 20, 0]
  - [71, 0.5320425337513655, 0.01081334243091828, 0.07234219993439614, 0, 7199, 6, 6, 20, 0]
  - [72, 0.06323565446214274, 0.0006806413768085321, 0.006295155635113757, 0, 7227, 4, 6, 20, 0]
  - [73, 0.15786190220611535, 0.0029920527500215217, 0.019137110355194196, 0, 7369, 2, 6, 20, 0]
  - [74, 0.0017208919247437623, 3.2913169482393826e-05, 0.00022860400522985567, 0, 7406, 3, 6, 20, 0]
  - [75, 0.2177245664427801, 0.0027641352720523572, 0.021721946474642935, 0, 7585, 2, 6, 20, 0]
  - [76, 0.1628751793154774, 0.0037096987013221284, 0.022859056668921584, 0, 7659, 4, 6, 20, 0]
  - [77, 0.6524639179635996, 0.00780694070790908, 0.06602098220611394, 0, 7722, 4, 6, 20, 0]
  - [78, 7.906902983806656, 0.12050554984308016, 0.8789942292620474, 0, 7891, 4, 6, 20, 0]
  - [79, 1.0805593923659063, 0.02079826175225155, 0.12415263132734267, 0, 7996, 4, 6, 20, 0]
  - [80, 2.890028782487919, 0.07449574383729622, 0.3914267120349126, 0, 8093, 4, 6, 20, 0]
  - [81, 0.7987792072420152, 0.015537078192410975, 0.10609939553530932, 0, 8125, 6, 6, 20, 0]
  - [82, 0.03256518130651329, 0.0006192827715279093, 0.0037151706773010623, 0, 8207, 2, 6, 20, 0]
  - [83, 3.026685305023631, 0.030282368901066007, 0.3011498579990969, 0, 8399, 3, 6, 20, 0]
  - [84, 0.01504851727318372, 0.00022099084236946589, 0.0015514351631531512, 0, 8467, 4, 6, 20, 0]
  - [85, 0.8941240680763893, 0.009539591557862704, 0.08896037965367436, 0, 8509, 6, 6, 20, 0]
  - [86, 0.49740325371301697, 0.01020357720469478, 0.05643319544952583, 0, 8629, 4, 6, 20, 0]
  - [87, 0.4432307224926193, 0.006920195961797948, 0.050130727847549156, 0, 8761, 6, 6, 20, 0]
  - [88, 1.4262288601716133, 0.016745322594612356, 0.14278603065725975, 0, 8896, 5, 6, 20, 0]
  - [89, 2.2187616669300274, 0.03220283902028383, 0.23470323376875402, 0, 8976, 3, 6, 20, 0]
  - [90, 1.448393087258888, 0.015282332634562707, 0.14417147371836633, 0, 9023, 5, 6, 20, 0]
  - [91, 1.5373578117007047, 0.023362120439318866, 0.15910884939880657, 0, 9126, 4, 6, 20, 0]
  - [92, 0.07422856942278375, 0.0007495397792844341, 0.00738513744491491, 0, 9213, 5, 6, 20, 0]
  - [93, 0.005158441104765479, 9.65345662174958e-05, 0.0006448500711589919, 0, 9310, 4, 6, 20, 0]
  - [94, 5.053815826785394, 0.08171266705245468, 0.5856509398477789, 0, 9405, 4, 6, 20, 0]
  - [95, 0.1458222012109949, 0.0015073636790797216, 0.014511152624467626, 0, 9513, 5, 6, 20, 0]
  - [96, 1.4323547765933584, 0.014531038467850694, 0.1425059388834694, 0, 9654, 5, 6, 20, 0]
  - [97, 0.22453905217916253, 0.0035720114274290847, 0.02383690751520822, 0, 9702, 5, 6, 20, 0]
  - [98, 0.2537832349494943, 0.002693340102810517, 0.02527984654530869, 0, 9862, 4, 6, 20, 0]
# checksum fnv1a64 f88f97cb4f9d0b97
