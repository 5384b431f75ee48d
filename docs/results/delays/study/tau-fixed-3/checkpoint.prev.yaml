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

rng: 16274150531349079715 15864392479384537778 8029050202188260102 4957903389238521065 14070905151489548132 17847569082794784988 2553753174636249152 13170286739466662054 17061078936659956067 13385745512061244293 16105258368457458081 12015706759535114150 5272870068346033397 18297110393442973278 2118001518278006980 2996026127393282524 2453974268945530571 8010780948663298261 4463401024444233862 143539305893754355 9224842949178825322 2961588911993874320 5642450263183282215 16085615821572876536 11125212946716046477 15632733950341439120 12340693932216118364 14182478139569271249 7345655392646716140 1836681569211809759 12697196960828076004 11617143206510374496 17171936741950443703 2946074613116662267 9671914265813522512 16785405803639908509 5813954053328596388 9292670054974487471 8496963288514009391 6287102568867353183 17994557382484523012 7330624585701933894 9543931397128690501 13855720091750721375 14079755714247321001 7435400041555632584 14884011155581387174 3992092393345620877 11378492396313568600 6124168220748998013 7524437042683607804 17274056046673399388 1249461471427007491 1371217702970728982 2645747463406593876 13482240849740935177 16731213628176292132 18157901838068940811 18287668389316397468 14871526861076102953 9009582180003456211 16850062373546568609 9455541838666141781 6753542298112690672 16830299708664830857 15513775666064980677 12541552887173050354 9383048014701689450 16499346373083548184 13562484153937877035 14358003743605857286 9196221366623566717 5471851838993792 17664478769772351778 2975056241391467659 16791078685357682229 6033333060658181473 10569830115001968598 2652849244774945675 17704651797359273461 2423287551278947359 10697160407371395053 4379251048888661626 15328143888475909947 11328946862508605782 2370483252147401129 10039759269366253185 10817003731521170231 3984233370203912078 7868844559986383416 2387935318079801591 1608145532981158019 7132907808839189297 14380131676144332522 10267064373123814498 2025718863864249482 8467298380199552525 13839715414234565819 10489842783855499785 7248515563913579968 10548184876441491603 2791608073598468528 3974796068588408477 11137281421211597828 10572491179238403362 9081535304980445352 13739972472073607246 9257292084336360150 17645535568828379546 17050880577790193524 5320375936134781713 4824019185503321882 12081999435676317873 10668515344621235330 15341557193029678572 12502641399008761870 17536861797845510895 9488581392110128662 8353941323457990500 16890845880861750341 16736844431783042991 14337741194191368987 10090559028893040095 17417677390693257434 8493749081087650955 13730008814277932191 15314255797748284993 2083624113538475478 13319849942374361994 3624845995294441727 9561072554446526597 4174811511287964989 12070487726755595763 8838637158567966343 16145310300958367553 552149412115975172 6324341832188360864 17532765309228479478 10667558663084576180 192152039357526659 331513821914558202 15896187841346190530 7342833023225074071 576004170642191614 10682493794733181063 14361902230562467760 6315686998575103582 12264577025233569585 8850239713508117693 3737228126219086382 10652134945152662507 10543134281512099547 491008699748949124 2683414287594614382 14833343784207792074 14450228299404411995 4422229569910272102 12448003256380767929 8506735119979770183 6131104103443959962 5264390924648541343 1194572277254644096 1900461100465646043 2017218012334214692 17820928225702806845 12738219258686702241 7424183610817732536 8336525573327981406 7513260524315790762 2515086203384380254 14768853561524097709 11620699799919610953 17014730758440936769 2881104309714371234 17450480769446138166 15813270600689040830 9623423980509646277 10111473714833185557 1621434383367942602 15158761167897094095 16415042481815739571 2308662080150324165 5170360766658178070 6269463844022287531 17659792729220718499 7049637708942799393 11860712727495747126 518041871447693777 13657439345230327173 8425647532104270489 7444459043555492018 6304102711820592759 10821011630818301521 2282471259058942449 12831094184785167487 5338524429382364397 13548169852285335896 10624401312576081131 14411118471554818706 481656126669518454 5057386400010800937 16079907020848323929 17480553620902213111 624216488026185706 6152095746751030590 14152593472419617748 111152560391800839 4742025905338725217 17666862413997310865 9073584379656991570 5846350506457563686 376215901777136064 16958660755608478755 519249227393580968 4174883190341282103 499110920534063836 8947423417792349040 1487659148003571827 7648344480700283109 15840564410397701219 10876107011366137213 11505576912047314139 2665358038710052944 2249164530270264312 10832977395542881436 6333626716936043046 1454483271091408632 6434189792954740510 14520089204744857713 8088843536676193428 13709703587242120352 13816661132184089570 4210307407951570206 10920495532677699398 3848312087912709308 17753002212952497000 2011380056846804681 12341280369218962066 17438128890544791798 17336231322639214474 9929629853830913588 7683442353007736382 18203102886490506588 11252817247275553182 11283299293821219218 9870242036369355907 4701112803247003304 18090281995163896615 9181424253255855852 15336537006075089539 12312367790645085870 683464839421795458 8406727664207197739 16428713463881579217 5947635611814496309 8266736521951312913 2339051540415731352 4204276242207821676 6813492986945935269 15649225479460355146 4851971921635388218 16048108264780207460 4968293384836708676 17352935112236088425 17409753144251209931 4882992302315838539 625372924542547149 2956710544394458909 8992640259435651097 17708281010152674143 7240344215989669430 15909281973243340848 4076522931508364290 15993623731771158955 10435923926897518937 17885935221251510546 1615638441640190826 2314606626927048739 17950708565335552319 2529993202000980898 15609307715253963024 10887485485940327987 13837458435096797118 17792210040073770627 14868976395775512141 269699771355847866 5410802606263633219 13660243112024394993 929391367549878036 17171088035944733440 15148999842955901133 1989368609163576159 12477583167023184228 9691787317599165789 1459528575397681699 13527527593662935921 18100919945037314007 11993055711819033448 15581128388996014193 3374225778530092946 16109807026143745624 11197329423526695597 7329500039280802204 1567276645053272962 16154002243451810469 66454084182223156 14890668184914666366 16801698888863234631 2147342915705664138 10752276775898665870 8157045390447855447 2702588704556314339 218
next_genome_id: 10000
next_species_id: 166
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 6, 25]]
  splits: [[0, 7, 10], [1, 8, 9], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9748141207512848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6878903661327245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2850130090124965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4042719750712722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3411145950583768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9748141207512848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8067820130859213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7843140923100307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07529718394577861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7979686736697977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4731113318022488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0431898767876626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10544522700189113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9748141207512848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.959929424033185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0066347396032096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14534424554702752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8867531911131654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.840965645021971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3729093508052308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6578876470535655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4497600676035274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.388752118041599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04931442212693882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9690858771985756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2335424148868761, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1913598181278267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7015353760130956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.550494824137034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6449907254872331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.551272709671783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.978134799532522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.421465966056747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9281226056989564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.738795820077388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4766026665103644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04931442212693882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.096389148926935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.97743409462135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23347066656242488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.352210717862064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3487284976292673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9066707860922858, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.60222129742811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3391677274561859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1587807404566302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.06238836918733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0060919720550612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19743875172376169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6082743558907315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04931442212693882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9814810074607825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0826695256514212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9366157230943105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3932802579081831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.839097608761902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3128598278244668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7208391888669434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20351933842258646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7168936334201663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07104539631962858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4392895592528274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04931442212693882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3028741925023724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8943649912207319, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.328993344168663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1960823436875683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8812724105699083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.60996517487714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6414269851795735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0372955800338013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2654940433217572, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8812724105699083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4580441840165026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5793942543136595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49883635722146535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0372955800338013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8698010092397509, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20039629616103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3546587303793367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9011298293153056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7371976215425606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36761823103266017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.505298344483043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0465908749387132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.002878940091158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3663734102309388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8698244191601845, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1794984075261459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.207574627951878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172751326138391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9494781808225872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2620854612344571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2129090402876503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1896941528752782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0465908749387132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0264037463262214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2210354354049458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8678230172260128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7345993125424926, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.530112359285327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.422789288995717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172751326138391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9494781808225872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0696094376147685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2620854612344571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2129090402876503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1896941528752782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0465908749387132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10560319422365494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374761199781954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9199293475705559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9233602091511757, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4050590162509902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.216287595313928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20039629616103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.061592170010809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3675396587035977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9332826928692963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9297865863782055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8711664505571164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15127122298578483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9362674333156591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0465908749387132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0865054349627945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.838897030670814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1832791907946003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4341707820679601, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4050590162509902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07462718068925416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.207574627951878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9494781808225872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2620854612344571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9362674333156591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2129090402876503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1665324992042394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4095380414705142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6180451299135705, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8200409921207132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2210354354049458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3663734102309388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5863385290374061, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4050590162509902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9208759946855878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3546587303793367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9297865863782055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15127122298578483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9362674333156591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6545977542593697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0465908749387132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0865054349627945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.886263116156313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4341707820679601, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5506565970430763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.624548271816778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.023243086068732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1191041117878995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1971787293697599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7997651913254277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.73657086882022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00954682957746783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7186512061256813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0988201744351844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5901870992579151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04322971389397434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17046177676546814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8396994711296761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3483830784470108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5652473178534154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.079240565386316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5972597022650568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6292572898126183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4073308355636283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5251373142354325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.696089997996055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2205868470235005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.639969190384299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4951031133021322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4184079487615039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8471115530239395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3806431343883322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8972342873603447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.553493193254133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1191041117878995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09965655741804126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1220777578146617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45837959698121655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38701650990513914, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7889142264939129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8087148345188009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0677530648145086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9703001985071311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5901870992579151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.074752174801934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3483830784470108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5652473178534154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7531057857820177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44642953699085786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00954682957746783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.09056850207178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0988201744351844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744055535508476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.862593582840969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38725280222238906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1642367721947942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7531057857820177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3241289129947882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7681530110080357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.031440362733075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6822470015165729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.402795117138189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3205137167307008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1191041117878995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10268665570724347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4699436042715974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3039876952662315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.023243086068732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9687265233442641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4674834418249323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5154298080971682, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0561220424232785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9944822440315655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.936821109158723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.111705923889848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3212444646592014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0366755270664132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0173445289865857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7194586679948234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0131037064394532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00954682957746783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5464871940807299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5901870992579151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.023243086068732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16588059596837595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6751827638284472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3483830784470108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5498035829046174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7531057857820177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3468439862971051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.437932651445122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3236636668580473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9154023984363944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4894726994766865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9181878600701783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5901870992579151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6413285320585307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.787735206661092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3483830784470108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.00826199800954397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.426360197232647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7866847458288226, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.282200557403995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44236311750962076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14816392805934198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21140874492413603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.309849508394124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.262717232230981, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0166218339646915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3009276882811406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8169326938870625, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2608212796762095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4093542311245093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.309253987303574, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36951343444301277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.926233650585883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.259239630798497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1763040975010708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.46542128954884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44236311750962076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.10901469885097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5352345147644972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.911517442097296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4360102519644455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7560383759051683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34512712460379846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8752734423757094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7737390615747874, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2179679033367172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.6962978572885055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47432219486050997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.105303454304531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6209448399934008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5204757428564294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.623442079491122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4327165958951725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8732420091890438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.428375318954004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09524345498088571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.282200557403995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.889026121729886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9097447756729252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7578921338394929, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6209448399934008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2368041617202112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9313053993164884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5496207907505795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6814447097773028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.270162048768229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2149540284839948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2642352881969344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4111607289960535, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8060070538547717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5801734197427797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9628077207436485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43328815643331053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0213272458312082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44236311750962076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03788746118314268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2812191696317745, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4930786711242434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2083212775455507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1493813117553073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23188653778843443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5240746686254348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31856394972871044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8089956989189395, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0019430870226015973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44564625781220013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.116660403171845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6209448399934008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3372054330066255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3892792975206664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.309253987303574, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.058270722457307134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2202429629657348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6423076087225814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.181097790419118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6209448399934008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14201144504702, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38868394595967426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.282200557403995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9496870231052901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8959177010450194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3518669120834113, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.401786118544829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.282200557403995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5736177037873389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.240354988768395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31456554262298825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4995261280168858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512796146328238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8789312675041114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.208075666460922, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44236311750962076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.77937142826729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1011979808838444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0055512772139528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.309253987303574, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.23841257042808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1223848753478902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4257388164194706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7825333317284537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6209448399934008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.309253987303574, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.177206904185086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8518444192692282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.476257024124946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.838883178296859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158769587946897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5407482896009315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6371476109459646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7485096995843656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2307345902004272, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.177206904185086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8518444192692282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.476257024124946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4057895826877869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11194821619509865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4153368882024218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06131898554891463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15936517906012604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2729883963048918, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.815191786070235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.177206904185086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0943856266756196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8459396812171023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6057669562186605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013232340869431064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.00034365858925933246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06639572810397554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2775096728135718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5407482896009315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02452909711576079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2009317228879095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17637788542105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6057669562186605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8137500711192809, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7158944976736304, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6887928830469345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42710259736986667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6057669562186605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7380263425154827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6121768365091644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.48346536722338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40823858358361764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8684252911676856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8700355496680559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7737488023261236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540904492501547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5275371250489951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7083198304604821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158769587946897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12447120043166231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.811295378947128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2670743083937239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.612083368023844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0404438252324275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7377813025189632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6057669562186605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.333263910807302, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7485096995843656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2934497352252248, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.398163389045361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37079282950870146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.177206904185086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7035442552018464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3596245353235212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4896937314167553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38123103835443495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4901645715988943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12944761620064094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7086191160642018, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5596081593516016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4703969563298083, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.1245543630859505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.177206904185086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9987394672734854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5052803731841466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.476257024124946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.838883178296859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6683760559278731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25735260493443957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45094922495512235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5407482896009315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2307345902004272, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7396523232304113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.476257024124946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16272293680502836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9727338144169648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1064529997666432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.243401236091771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3662720834718187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5717222824183065, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4629069507949096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5954049951840372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.838883178296859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4096616274574156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18345038555583432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.414736661589731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6005819707613396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.641030997588273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.36924331863664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15778164135913347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7989155443839027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.806009648797962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5420043901447855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.869607443299149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1648900675656901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0983584241026136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5532968694929072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.648032556364732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9521191058303398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3839799170898197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2630283608457273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32233147585331423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1196749307542877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7989155443839027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03866284006775347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11346398607172398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.585692309456208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.730936155124233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3177236246177217, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42042384189283055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4131757112353336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.040972657344572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.381946109960903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5189527676539407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5124877537026636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.251928333442792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0965404203922906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.792707351815766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3192734159381807, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2908108565907983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2193389949230985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25210075189929715, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17015491928498105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.414736661589731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5854852282191468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.037930381080338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32328165376657997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8720741919573507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5920296713028694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5420043901447855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4131757112353336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3839799170898197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2630283608457273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.325334694123661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0995799958509176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6550511942444671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31171239432913045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32545461502517226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8797982966327937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9031320465252208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6141468596466626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016286444146376755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.585692309456208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6195472889079031, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0556799215024157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5022509349881312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3862637904975157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4131757112353336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.274714521764719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7817077728915276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9056787309180827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0647854592793622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4306599377828735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49892517372926637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33695868966906184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5124877537026636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.251928333442792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6423427401508799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.108594539805259, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5161685966798446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2908108565907983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.024428957751578717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5045523808732275, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6191825023587705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2630283608457273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.646784727524915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5402478717351666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.021845881705029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21336986524778845, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4273646011601383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4131757112353336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2886297209810473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.449758166407767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4511353293780647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37730844796876883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9658259049395101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9021138841428336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.251928333442792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.215158096235239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9530310961266348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6185214939389817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9484224987711873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.850171175548268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3839799170898197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2630283608457273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9734845935581602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7706827899207456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.070150297453764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7989155443839027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06658171111552633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.251928333442792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.619746346191385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.365960942640258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.585692309456208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.730936155124233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.775295259853896, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4131757112353336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1958059017405458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3121782416692087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9437813389882656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06658171111552633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.365960942640258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13190239654259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6756400331054935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.056369067144254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472818430593633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3159276620037032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6203407309200988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10446093003056214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.049807436002054, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.931328928831087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2696834351861963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4689220652215673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7975664572868881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6536065199708667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6854924640073622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5710259155938602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36659320849699084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1960916570491096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1087724110142307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1785652351074583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0858346065190678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1450596958877093, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30397885238326844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.522617866376431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.768748726731981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7975664572868881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2765396828803786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7343669681096796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19627561098407914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.444815750780854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834947929357176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3904660898800081, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.741876587002541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9134288202710978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.163393848180945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.4435354017065745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7975664572868881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0779654111776895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6854924640073622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2707909467689065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6203407309200988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.761239357391517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1209713146475635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8352887430660405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1143397212968282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0017534781244684, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30397885238326844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.163393848180945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0832619925988705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7975664572868881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2765396828803786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8717812760977743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6889980581541622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6227314762817289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1770298150730443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4202941497924044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3904660898800081, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5178945991528213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5713219506954907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.203445449478344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.056369067144254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2765396828803786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13312259928620854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472818430593633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2436746768410375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8725265173565864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10000639368385764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30397885238326844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.163393848180945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7975664572868881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2765396828803786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48152118144410017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6854924640073622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5555966528078276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6441594272185731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3904660898800081, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.793049452564187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8147373209859725, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21895206425032926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5040911242345546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3000826174997242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6854924640073622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1765148473063326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48555222886987837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9178046686823915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4952744015812527, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5098419490012939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.521798024543512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2765396828803786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8825525614278678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7630220178205005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0693785651115233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24254486077620585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8367292128638861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.049807436002054, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5825238636614489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.239077981865091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0934982699061124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7269469726586721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6370980636831347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4372870667002604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1072903465347639, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41076772239301074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1907685959918466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21173873848092217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2085702771296933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18605273663435, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.543945726881085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4379482301416193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.465515409195039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1672854076656402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4883542757671495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3485065476633737, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1050285774994077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3018197954981938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4988367114491574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4549800975362097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8341027307495925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8354913330360625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2428305190128961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1926218268150417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641018463119301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.154008739930197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6405664773274624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9719807002377272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6509035677214645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5430685870018719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9489673783730836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.211723952398013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7917568537387342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3604493737343547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3226538444089337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7258351639768745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8938552327170123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00012498279576625415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4031449248953583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3460522750102366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12369398642370734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6804590083723951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18229197585820012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9247859556071414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07044783514896391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24609750766225807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.54515072781604, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8934797981278386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7723302978945559, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.721677589043743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6275038459850957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5160538793017677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0334542167805687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22433429616605655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6381617552226583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4174990006091189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10445949618133182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.062777627936442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4707771687959304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8370711021009343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2311159236578406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2243111205733794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44340449361207274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3415863931317032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6733232922896695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5003543321436943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2598179438448986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7672064692380816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11717838134674285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4847088941431902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7446978307321466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7216269533719519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6264484845100902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7459846996536936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3091193855022506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.131575063411549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.147764967149042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7189388569487498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9619815102672664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4285241279822124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0012707717965256826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0017649549447931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4300248374476716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7115069812815356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4051780074466107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2610701377006572, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42188253213016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9075736395402245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2462840848701138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7751051281007584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35371057701533926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1405455097736308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6749722665432099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.22781907842776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4903491043050696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1294743448510474, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21814655011044504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196203791857961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13832727861755273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4158490695871938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3462598684844174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.551854783284635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5465751797120022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6420846482536677, enabled: true}
species:
  - id: 100
    best_fitness: 10
    last_improved: 74
    created: 72
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911]
    representative:
      id: 9801
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.04931442212693882, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 115
    best_fitness: 9.278700980365832
    last_improved: 91
    created: 80
    members: [9912, 9913, 9915, 9916, 9917, 9918, 9919, 9920, 9951, 9952, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962]
    representative:
      id: 9808
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4050590162509902, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20039629616103155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.3546587303793367, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9297865863782055, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.15127122298578483, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9362674333156591, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0465908749387132, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0865054349627945, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3663734102309388, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4341707820679601, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 95
    created: 81
    members: [9921, 9922, 9923, 9924, 9925, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9976, 9977, 9978, 9980, 9981, 9982, 9983, 9984]
    representative:
      id: 9840
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.523886691507305, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.023243086068732, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3022346142709093, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6962858847338758, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0573823230938566, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9506645984361366, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2899174381832466, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5528660725845391, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3670563363383521, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 83
    created: 83
    members: [9989, 9992, 9993]
    representative:
      id: 9853
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.48152173263834674, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.702622189313246, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.735526421242742, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.98419225496221, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7473853894359155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.038654303398556744, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7281975377313703, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.10713638519483482, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7442287773803014, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.36106690348834874, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.9478105655165887, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5450611683030968, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.064108084449005, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5641516916402425, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0701811723136356, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8076364761028183, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9983557188577459, enabled: true}
  - id: 139
    best_fitness: 8.608318368858571
    last_improved: 94
    created: 90
    members: [9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950]
    representative:
      id: 9867
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4390287582476879, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.538198817642258, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.318029577053491, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.45570661614576635, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.15586973160182005, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3045650445063433, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.41973691643747535, enabled: true}
  - id: 150
    best_fitness: 8.183502628226844
    last_improved: 98
    created: 94
    members: [9953]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9521011252527607, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.826799393083845, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4401830354782694, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.5887134747696825, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6169791227390865, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7642362583008602, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.01555519968348884, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1664463564291978, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.529354851121271, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.324075768214053, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9880489597060818, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.7650973872941056, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7638024235916594, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5407482896009315, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.012888538111131997, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8074975370919961, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2307345902004272, enabled: true}
  - id: 152
    best_fitness: 9.792165277002933
    last_improved: 96
    created: 94
    members: [9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975]
    representative:
      id: 9892
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4131757112353336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.3839799170898197, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.2954206634693306, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7581196613267052, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3252762099951357, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.36106690348834874, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.251928333442792, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8544678051712036, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1937247471856445, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8076364761028183, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 159
    best_fitness: 9.983796463895233
    last_improved: 98
    created: 98
    members: [9979]
    representative:
      id: 9824
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.30397885238326844, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 6.163393848180945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7975664572868881, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2765396828803786, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6854924640073622, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3904660898800081, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 161
    best_fitness: 6.16421158566522
    last_improved: 98
    created: 98
    members: [9986, 9998]
    representative:
      id: 9857
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.217993662757491, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.766746929730212, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9639751132118828, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0817153613272037, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.4404184313062203, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8321175707220319, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6493845728101721, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.14682626425011414, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5841622601754808, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31900761521569887, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.72582168762185, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9579729043022143, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.374474792344979, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1395387918505833, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9527275478848634, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.0220819378802877, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
  - id: 162
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9985, 9994, 9996]
    representative:
      id: 9850
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.217993662757491, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.766746929730212, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7516147423730537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.903854865742951, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.0069298818491124, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.45973397259073817, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6493845728101721, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5841622601754808, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3703582429183738, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.9154620728783154, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.06173999689699228, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.16261866632400235, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9156734303558689, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 163
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9914]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 164
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9926]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7889142264939129, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8087148345188009, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0677530648145086, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9703001985071311, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5901870992579151, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.074752174801934, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3483830784470108, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5652473178534154, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7531057857820177, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 165
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9987, 9988, 9990, 9991, 9995, 9997, 9999]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.543945726881085, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4379482301416193, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.465515409195039, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1672854076656402, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4883542757671495, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3485065476633737, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1050285774994077, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3018197954981938, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
champion:
  fitness: 10
  generation: 10
  genome:
    id: 1019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23738766342182727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6121776693779641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7305145595208838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35561434686960847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.095066330533081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32713813465812336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34324434629635875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3600629539303637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0149754883689497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6338832499544682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07065024141162929, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7767862823680958, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05437192015490694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4139915994646297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43707321830258655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9638835516076394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24076604939083363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5192450286464723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05127577787099993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35736111396734166, enabled: true}
history:
  - [0, 0.576933173137774, 0.005774171673362179, 0.0574036514542625, 0, 80, 2, 6, 20, 0]
  - [1, 1.8474034019995638, 0.03221015374551827, 0.2005263943632044, 0, 133, 5, 6, 20, 0]
  - [2, 1.8474034019995638, 0.02398406378845308, 0.1857426583084948, 0, 200, 7, 6, 20, 0]
  - [3, 4.269560574765351, 0.10559272292002209, 0.5914203899067032, 0, 345, 8, 6, 20, 0]
  - [4, 5.193946354302183, 0.2475251674558329, 0.9728122897101118, 0, 407, 3, 6, 20, 0]
  - [5, 5.193946354302183, 0.1321791110059066, 0.6665926416959651, 0, 500, 4, 6, 20, 0]
  - [6, 6.8449638571436795, 0.16816323954950807, 0.881863940833344, 0, 643, 5, 6, 20, 0]
  - [7, 6.8449638571436795, 0.13781899647129714, 0.7899663195136845, 0, 700, 6, 6, 20, 0]
  - [8, 6.8449638571436795, 0.133873632739215, 0.7631255248408316, 0, 800, 10, 6, 20, 0]
  - [9, 8.907504366692091, 0.8431604121015084, 2.1571921625819845, 0, 947, 4, 6, 20, 0]
  - [10, 10, 0.7408640134744242, 1.9675897923909966, 0, 1019, 2, 6, 20, 0]
  - [11, 10, 0.5017831463513999, 1.6415590655311398, 0, 1100, 2, 6, 20, 0]
  - [12, 10, 0.34325841510662747, 1.5715691117967518, 0, 1200, 3, 6, 20, 0]
  - [13, 10, 0.3678800202670703, 1.4525440919036599, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 0.5752552925872358, 1.875282348139433, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 0.2792161592678718, 1.417226843768718, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.8975524816134366, 2.5916655414335716, 0, 1600, 3, 6, 20.01, 0.01]
  - [17, 10, 1.2270262937600513, 2.937216212751711, 0, 1724, 3, 6, 20, 0]
  - [18, 10, 0.9467310446732868, 2.4672590322848422, 0, 1800, 2, 6, 20, 0]
  - [19, 10, 0.5160939454023966, 1.8966315531826246, 0, 1900, 2, 6, 20, 0]
  - [20, 10, 0.5154648368523356, 1.9345678991244417, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.4254863227183949, 1.787805756452948, 0, 2100, 2, 6, 20, 0]
  - [22, 10, 0.5784012466472341, 1.8432367283145161, 0, 2200, 2, 6, 20, 0]
  - [23, 10, 0.6734186822030641, 2.0666433537111777, 0, 2300, 4, 6, 20, 0]
  - [24, 10, 0.6693320285091953, 2.056056341413105, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.7579531423080177, 2.146689210160968, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 0.8612319661006776, 2.2508427210796778, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 0.8862151187325922, 2.0401210949091384, 0, 2700, 4, 6, 20, 0]
  - [28, 10, 0.6057001397878544, 1.6816436110580675, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 0.6706870079096328, 1.8349850272831087, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 0.7276776478579836, 1.841419565361886, 0, 3000, 2, 6, 20, 0]
  - [31, 10, 0.6330385434564527, 1.7115672427697826, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 0.8045433757411042, 1.849565843942251, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 0.7459963552072993, 1.8311011743640901, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 0.7860718118580321, 1.701059201105722, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 0.8099837057293972, 1.937512492085256, 0, 3500, 2, 6, 20, 0]
  - [36, 10, 0.6394088393472775, 2.0461875121935114, 0, 3600, 3, 6, 20, 0]
  - [37, 10, 0.511523993227468, 1.5980987123093784, 0, 3700, 2, 6, 20, 0]
  - [38, 10, 0.4781461602660388, 1.430937424092605, 0, 3800, 2, 6, 20, 0]
  - [39, 10, 0.607376638477717, 1.5899162532773117, 0, 3900, 1, 6, 20, 0]
  - [40, 10, 0.41884322322339707, 1.2945364494427245, 0, 4000, 3, 6, 20, 0]
  - [41, 10, 0.4880304141133439, 1.5225577750259893, 0, 4100, 1, 6, 20, 0]
  - [42, 10, 0.4204789383590295, 1.3986223279506544, 0, 4200, 1, 6, 20, 0]
  - [43, 10, 0.37117594668127846, 1.3039311741789852, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 0.27083868885734247, 1.3604658237654899, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 0.37994331260568404, 1.3230729414996256, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 0.5867007905637606, 1.7882211327562705, 0, 4600, 2, 6, 20, 0]
  - [47, 10, 0.5178257667814534, 1.7181426237425177, 0, 4705, 2, 6, 20, 0]
  - [48, 10, 0.2909742276193818, 1.4397695933100219, 0, 4800, 2, 6, 20, 0]
  - [49, 10, 0.35838682337359595, 1.4863855844083156, 0, 4900, 1, 6, 20, 0]
  - [50, 10, 0.5544730438512491, 1.6801865132263167, 0, 5000, 1, 6, 20, 0]
  - [51, 10, 0.5682021508342141, 1.7435511847351997, 0, 5100, 4, 6, 20, 0]
  - [52, 10, 0.45555576817676846, 1.2928600359645566, 0, 5200, 3, 6, 20, 0]
  - [53, 10, 0.47637334114352337, 1.6733288828691917, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 0.6150712413381015, 1.612601065840255, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 0.5271287499900538, 1.5182682686855589, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.056846717997615, 2.0147860669225603, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 0.7536315744323207, 1.6254414377972426, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.1469838802164674, 2.0904907628813665, 0, 5800, 4, 6, 20, 0]
  - [59, 10, 1.3002874170447982, 2.361815021460399, 0, 5903, 3, 6, 20, 0]
  - [60, 10, 0.9262354104766447, 1.8117350986542784, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 0.7615598896319176, 1.7861192949349363, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 0.45315978934377676, 1.233038631860422, 0, 6200, 5, 6, 20, 0]
  - [63, 10, 0.7559274454826216, 1.543751305234479, 0, 6300, 6, 6, 20, 0]
  - [64, 10, 1.2710874569803783, 2.509671712287831, 0, 6426, 6, 6, 20, 0]
  - [65, 10, 1.1164107127616438, 2.216524103282357, 0, 6500, 3, 6, 20.01, 0.01]
  - [66, 10, 0.7765439984266869, 1.749693007263402, 0, 6600, 6, 6, 20, 0.03]
  - [67, 10, 0.7868916476100426, 1.7803499517132277, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.7194622551956594, 1.5232087234037288, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.0826373829248568, 1.950702238273151, 0, 6979, 8, 6, 20, 0]
  - [70, 10, 0.8738544140806368, 2.0383989991822786, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.160592382320798, 2.4457341102627614, 0, 7100, 2, 6, 20, 0]
  - [72, 10, 1.4231789579770058, 2.4168770544747735, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 1.1121369802691374, 2.2761492449326166, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.7166295961575024, 2.77292767431986, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.278345860245232, 2.53958991164155, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.6754631695230342, 2.9543913588259185, 0, 7600, 4, 6, 20, 0]
  - [77, 10, 1.3915141005762428, 2.662982240043673, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.1065214777754733, 2.0893601129676305, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 1.790184888084149, 2.7005349254754685, 0, 7900, 6, 6, 20, 0]
  - [80, 10, 1.133931744874273, 2.4477779507321245, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.5592027037427119, 2.475782296111622, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.7943671440446354, 2.876048341139385, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 1.4478899348229681, 2.427900753374957, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.2363330283511536, 2.3962470245205476, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 1.3683097105396242, 2.5959520114377503, 0, 8500, 13, 6, 20, 0]
  - [86, 10, 1.5783662377304224, 2.9284686517604483, 0, 8634, 12, 6, 20, 0]
  - [87, 10, 2.124158886391421, 3.3827442821193174, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.4007696469355542, 2.8345672995605145, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.4266670318849863, 3.4124316616487858, 0, 8900, 5, 6, 20, 0]
  - [90, 10, 1.4309404375344392, 2.7899815975035396, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 2.362778322992389, 3.1095834588354676, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.745352437619312, 2.729657475021017, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 1.8808717302198192, 2.994075242126154, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 2.2125182180216902, 3.0346212915538326, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 2.356704452314036, 3.482910245657509, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 1.8101896365243655, 2.981569913812479, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.943426719600123, 3.0058736406803694, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 2.4947849065191168, 3.3239164527262504, 0, 9800, 11, 6, 20, 0]
# checksum fnv1a64 c1eb8d5d47fda73b
