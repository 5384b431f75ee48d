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

rng: 3700065437422268555 735839099652278677 6925360609551828756 8826922408574073930 1235321750684056398 18330109824674434842 2536602859165345353 8187249057958961650 16530241824831447531 16978376363464427239 9907250831232490206 2201166255832966448 8457051574589160511 546205386632635296 4064797267320630390 4797976420906382667 10491405131521542063 10751083100662862227 5822938537085623479 3163154114918704917 508064116872140906 7290741758401599072 8099949931230781286 3877592369331090705 14161551641515665371 16356293624230363522 494697747891846757 5109788144794509749 10614662236133555029 7364017440167374681 16188538611156470934 14760023819536848951 13981087320670119410 14926625079049394662 8786206929479969685 2058677270604149145 13197520612545070503 3758447392562695861 1402533909897067527 14943815500161174060 9053704556553921733 6316124861162685637 18379329992780769185 13519403993776452725 15183163068514178087 8566847239177102301 988887496595261055 14106244687057047841 15049946959953839792 8041396955824631737 1342258592231112680 13542419049571068457 198551289191996704 5357451215833142765 1811504834647986350 9990390766808431514 9149111290439435801 14303783614682171253 8044935936260408799 1390215360535744142 11347305607564166123 2389745017266092259 17339375049461417502 9563749894923631758 9911712880672182793 9932688946228408136 1055645859664407898 16303847944367496410 17646882529729582768 9992573367817676410 11852235317572797819 9921053178721159065 8862440906713196473 9214357308144324724 6409461432805633437 15756891633772730712 8341345288641579125 17730365067484449049 15513264654593182779 14285404717882266613 11416351117584807366 12749886214056468941 8281163559387679274 10072306133423166675 12453427414704762554 11329167603098445761 12518067350171115390 13146380343096042442 11443406461327488071 7325868654274519754 1696846879360172809 569912375265120618 2478568929082961431 17612385689107061598 11085521827973371036 17383386039998768846 8719761033880840604 2491801849271129588 16526735899351121679 9453840839622954059 2143278959902792759 4705441142172398051 17108040085151133638 629965607686791375 1502018943521943557 17044053311151221248 9151625748594202432 3241213841207009997 7701156968401365841 18132663614020825499 12451578871821118437 15946134591415174174 2470498654917642947 5619726511209932184 11359528686630126630 15760310680729252941 16306293683418293299 11297776526263226030 18024415555081988235 5870290820745637638 14024749656662077102 16285933875113251319 11613694005037099416 17985184459160792149 2063713763509466394 14387429238529144729 14274027203019399111 17492781580867298353 11204403307009286651 2573819804035448055 11254548195468905419 2179827046365314950 8390224909771362124 6763691246458559385 831696660649169027 4932641523574800985 14970358680155072228 7879375780064279060 6354339885465219645 7123032553585535111 6378282410237097343 11307386494891868066 7989100529348132933 5641435689345934338 1135441493068068395 6003827852342704840 13560001804251845952 18063945905684518252 11412362940855226260 6679789927391552636 12796425430596536428 2325065251516700050 6437425989124087893 3515550224926423132 7708142584665388967 8100145212984148496 6948499795093890052 3215928405530317289 6324060232763213128 5811252517382104025 5700906767760922301 16870682714693847710 17597538109832323131 16180910945561556965 799433447487866713 4699022037597842239 5234881544299615429 14915649503341246677 18039171413066422407 10259398525886705543 11289321686940797167 16281438447610872106 7099878241299539148 4866870035894885795 11581534422788918324 4857867514443266845 7395284673805589152 12768273108208102327 3934859891379405108 10691153385316570829 10888749789874675477 12215228204515313261 1682055395104975981 7592458420465525257 13662736080143648706 18048740205131882057 7811565247131230399 7658673165241894201 11741585090026976014 5246391859651725937 1328226832940451238 17974290906201622349 6043156708663595963 729245431714344917 15903944515087133960 10985601020575059514 8671697059083733307 13463806517402976027 8894765330854906958 5282950546009829866 4390592628536121912 14092422605747412773 5274372369752307181 8202746661239629934 2882185743338596886 14758334298607137190 4181347756834824162 17413841554220822714 11924500245568434906 3982904608576799677 7954749976019727608 3762244043921620341 9317711305494647821 1650383088382462405 15377893787738894349 17235866492326015178 12611457023393252982 992293152790869539 6858179749264190589 14323544073503289267 18362591964391771763 12842435499317262014 621695138527462717 1894927109937186257 11338180176548063407 17358127561936015573 14333776596966441101 6317863434306561529 2857046205665539219 619909458768921355 16577850997855499202 8403534181627022239 3261522864706524193 1981087121321502849 1226545067376936879 2206673942877889512 1557450707353264960 1907113683292781920 595732109467316487 5850607030973897465 9099698088149973085 6476650956590627146 6017409560513455216 3189451555310206028 7783639075407669126 5920540328017977356 6486477714414616979 7509330931302675637 5688549187181157883 727289677549764179 10679103829323173913 5509840106502004714 12429402838593102694 2112099736745331039 17992203196096429212 15880256223754832671 6016891287751327636 11710368435646400799 555379225057392696 4734074622370225021 10571093551030689071 6005524552256041813 10256609753397397734 9945201274537337264 16890531437830128389 9208160368101006786 1935813672126164389 9462379846310294294 8051809111891440030 7440557625322601964 459040013980024714 8893139449214367065 14951744494882712327 14548141215995684760 13530473264274612549 7731528878016095689 9566156067687624199 1983352500256308872 15302529967178459871 15380094187408583950 11954844987949903870 5905834696986073168 16364760876940959253 12864716351422036652 7267949330730589431 4764212810737709018 18007766047492806584 17761406864793220418 454535515423054367 7447525770487197646 3248962137527223193 15689590462702994934 18312369995098382462 14119877577844510819 8486885297008637313 3847463594859041681 7026277340750138081 12782056415772991978 6179795427496692124 2646834428211399183 16724094424868155040 328290197285564927 5849244173044188746 7896924848953232928 8409629323153761186 10970878924346845316 1721971534641172676 15424886170594962320 9176612970761378073 11122094238710804786 16466265072405356299 13542880822788801468 262
next_genome_id: 10100
next_species_id: 22
threshold: 6
innovations:
  next_node: 10
  next_innovation: 16
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 9, 14], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 8, 12], [7, 5, 11], [8, 5, 13], [9, 6, 15]]
  splits: [[1, 5, 7], [1, 6, 9], [4, 5, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.042656942463708034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2237135071519643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6286276825314341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4951669103074958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3754574953081935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4551307595710923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9595775764186403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.36651699561124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004718716934042189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7839468110325876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.316380696627429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46404950379031384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2383656276623505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043162815297967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1558447087968795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6257062640397515, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5747457364011191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0169030883264871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7285556374138833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5760340798325603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6671497980120156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5160156654599379, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4902304199006776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0459030336149704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5655031876477117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506025688745801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.131849365648301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1036991905840356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.042656942463708034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506025688745801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31076095818514854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1957643275327086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8856531731690912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0169030883264871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8909796111581411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7285556374138833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5760340798325603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2651061902093752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7699616926632528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0441119383054218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9545527199735042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46404950379031384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2383656276623505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.384908488576868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.232664894315561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7661887443089819, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41638821576170815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09389630639586025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6368128761068619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9745948823685517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.273735267408168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4529509620719556, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9223290743869814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.131849365648301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.15370140992417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5866673475486697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506025688745801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023786381499068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36280503164649947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19548141196339308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09841635520194786, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5077714155697894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685640090752848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.122874384590895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1434355127817142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9705216041489813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6920011964417463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16495461088126717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7710437848365723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1722788424553463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.232664894315561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.968172557988289, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6119548183943679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7875148008907777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.515151817244166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9786423795878869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.18113918110655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7845128616812007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4908828558314062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8064582408890325, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1445216255935118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4920938455852031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16495461088126717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.052941057993095786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7931805667516143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.384908488576868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33736263199480593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1510149567518795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27689817809062456, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05804796951862473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09389630639586025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.213206291870417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.577832256720631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0502788156939433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5797235722327168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4486607640795488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5517122727635828, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02214143084224448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.048086227505985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8612529616037914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043162815297967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.322005832418367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120701068864693, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24797924614363817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.124565695819467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2639664333319973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.254697203819805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752319260883636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07223340061816586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1722788424553463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5719079980212036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3362640850423277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1022416309348138, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11366909174142048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.637594203672715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8380352067016339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.131849365648301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.689694151216739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.397073413984358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37920278276074504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8898631140942608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615177942431235, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506025688745801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49613117064249274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.380259257425838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1545277045291129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7839468110325876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8909796111581411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1434355127817142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8612529616037914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9705216041489813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8539489575887256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120701068864693, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8431518835810612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.577832256720631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1901856763115943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8450858895467233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0169030883264871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685411424145505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6905321382217163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2651061902093752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2854708589841453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.082594501806567, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1545277045291129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5193920266528137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.122874384590895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1434355127817142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9705216041489813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.888184932325668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.971476136409909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1357681754162106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1427052748929083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4778528836028344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5731805473821745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3054577509371321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09389630639586025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.026655944543318322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8345148117741066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043162815297967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120701068864693, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.020767700134301986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7659405924843691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506025688745801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8944992554796714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5034206274751496, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45738499363940904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027523243277515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5183002071719103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.012121413820825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454058765342881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4851769946600295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7958773034155604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20799399993264067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02312330754796334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2655114289996896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752319260883636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3754574953081935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22628186837010955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9551500107729894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5858046846309786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015075822204288603, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004718716934042189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10745766018244796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8909796111581411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.575993164636382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8612529616037914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0243761099251336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.279155420567358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9384924170485287, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506025688745801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.131849365648301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15976632088669362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.041216385102151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4197933677796781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004718716934042189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5697084690537275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.982108808806865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5727287883336991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8612529616037914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.131849365648301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120701068864693, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13182000534821003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2237135071519643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13867149886661057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4951669103074958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35668619001925966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6274927540010675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.835971120392716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1809859137453793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1059955183100958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2757870382666407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4988001202790746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26020911506984423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.124565695819467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1224529125564362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07223340061816586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8555974486998046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.291527800313913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7661887443089819, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6119548183943679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.340438941906756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7845128616812007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9002506483290897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8064582408890325, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28202379271949163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4534744154238215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1434355127817142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22134981427805017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.064141755838277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.61398548035134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9691727003997349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24797924614363817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17341907420421643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2639664333319973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1456308215253057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752319260883636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0706883100154716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.246276660645957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0313417988152997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3408633508766528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8942562150044386, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685640090752848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.724499232519329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35965788778698693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18505770090916773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1985020416655567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0123014157491574, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8634680234331944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.887268145372009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4951738350184989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752319260883636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22134981427805017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.064141755838277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9595775764186403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.436594386090218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7715201218866811, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1911527614027449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09389630639586025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.026655944543318322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20342350054350522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8944992554796714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1584109821251642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.062581167395893, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24797924614363817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6624202468126046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46404950379031384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2383656276623505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1722788424553463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0632557829667526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7661887443089819, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1545277045291129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685640090752848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6286276825314341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1434355127817142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4512132215753505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4551307595710923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44383947660559764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7694123911257869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1911527614027449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.026655944543318322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32598360929640735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5009562441705075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25380476270190433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6471730708467067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.095620845505065, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370488756513336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5146961332327282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2503795938641691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752319260883636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3754574953081935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8944992554796714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.478667510323808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3995924899271435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2513874785093073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8930278339358595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095902377685369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1434355127817142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22134981427805017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.064141755838277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602200341376162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.147571333840992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5036938999283642, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16495461088126717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088657596986128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.048086227505985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6122652722426475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.384908488576868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4700700242866809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.232664894315561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9421695100990426, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.990717730921004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.124565695819467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3984429406774526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6671802964186335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07223340061816586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.420123273340819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5797235722327168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.836691685924096, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1911527614027449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7406587820257386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5711858323315842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.026655944543318322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8612529616037914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043162815297967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8539489575887256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120701068864693, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6119548183943679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0774922793737343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.048086227505985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5403575566742616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7845128616812007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6986646386071536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8064582408890325, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9253295440210225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9575194296900205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05072491338241669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3695454618507408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8117654717556955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2859123603264937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4704100668987762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32570864776532593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0989706902024632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18172918216469958, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.786967902157012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4434605251395984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5861745866829307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.140362551377611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05553095170438273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.324294471597309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9132716727849881, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9759860872609654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5881011965225476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03316545976710983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.101316335902846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4481526432068286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5097292152558124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.194284061045137, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0438745003840677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.367819440173032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0596280357659476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10073716235669439, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3229510669128057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8617938177610225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.305072877285864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.628338151866824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.698924898795806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307377856407354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6602017295119837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5220417457413666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.336350658768012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7224000436080984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1161710421150186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8784956490770643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6154431645439121, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8737151736758411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.971414252134048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6386200360062178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7858599838551874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7005256735226848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.927545547092251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9714992233690944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14072039120626423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8948707217401758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.249841414793978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.052771713299899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6279959712067655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141341675646317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07066040249704164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8044434813190184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975761390548325, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48807687107279163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.369796543725859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.741268481486532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15363467871826808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11395203007346133, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7925037321197579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41945402287337075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.629882514454402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20559755725751638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2212295461573857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2066123512549627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9054911171979245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9815788968866064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0197640589403738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2835901832447467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.587951629330683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1023521204647078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.312501943350081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0342144638480668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.167832569695117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.818240665655908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010358283648542924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5021561523090226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03616661890461548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24347922074599382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1147840002328648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.298719980506296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1998534942488623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.559446575754365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5566433978183392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1885267592855406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0760745831679794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.987162255558422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6821933743947006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8524996203123216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.640368284741598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0892239642954762, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.106386724057251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9424978080309683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5919748251563617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2461462384130633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3293253177623154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6481266486833865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.617620326970922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6773231917474911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.226566741141888, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2873675861257015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4168649992443547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1180363536353677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.152339672026663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5360805532003785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4915290893676093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9500421444018144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.461373250519785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.515635799163441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7545926931902049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1847712327927542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6742427059597557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0500594036486708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9780275735679307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9003874445511455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7152698718840333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.494041582048821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7166293043362476, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8710777615244761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8032318611296554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8445226388443642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5095645057080087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2763290927891153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1210115847055793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.732239074713536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.166475302153155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317053249634287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4000864320185071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3046922478018361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8289958898657044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2326930038427246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2845317916098082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.315265838163959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5889759987895541, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1387694647915056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.071386966469819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.298944074245399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6173707084753508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5445485172853342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6278014846179122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5409781006645216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8473316325991898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.014106200745111819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6121865132516808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5043838000058523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1404410129052343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6562717889054587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8462330475857275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4117047974121242, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.100304206954174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9379768932288224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7915840817211386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9068506642773628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502101881447595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081586463753778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0143072549060106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5877428213196064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05599485354597189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
species:
  - id: 0
    best_fitness: 1.718767472692523
    last_improved: 5
    created: 0
    members: [10000, 10001, 10002, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10069, 10070, 10071, 10072, 10073, 10075, 10076, 10077, 10078, 10079, 10081, 10082, 10083, 10084, 10085, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10097, 10098, 10099]
    representative:
      id: 9931
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5027783054631308, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7588886358782497, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1861655140700298, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.969452542100298, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.732454774104317, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5760340798325603, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.06237270514078852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.4454195354817934, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3601730289462433, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.47419826734059534, enabled: true}
  - id: 21
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 98
    members: [10003, 10013, 10056, 10068, 10074, 10080, 10086, 10096]
    representative:
      id: 9986
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.24908235539479007, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8264773424409873, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1152635394923256, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7394937535789105, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.06156598540011088, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.3850973389044396, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.39240134302506935, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2485456695197722, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8371824938400982, enabled: true}
champion:
  fitness: 1.718767472692523
  generation: 5
  genome:
    id: 569
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.042656942463708034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2237135071519643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6286276825314341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4951669103074958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3754574953081935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4551307595710923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9595775764186403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.36651699561124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
history:
  - [0, 0.6949384438220464, 0.030202396354102542, 0.12142369274873943, 0, 89, 1, 6, 10, 0]
  - [1, 0.8882749888089846, 0.062241480226013446, 0.18241327981634964, 0, 169, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.110975575907443, 0.26366936257274104, 0, 210, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.25891223884160697, 0.3925500799381574, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.37608809799953474, 0.42048551965389547, 0, 400, 1, 6, 10, 0]
  - [5, 1.718767472692523, 0.42464527007605585, 0.4961110576060845, 0, 569, 1, 6, 10, 0]
  - [6, 1.718767472692523, 0.42138209551437095, 0.48031192681583035, 0, 600, 1, 6, 10, 0]
  - [7, 1.718767472692523, 0.5740223989115695, 0.5060130939008246, 0, 700, 1, 6, 10, 0]
  - [8, 1.718767472692523, 0.5571788882311761, 0.4729295586640056, 0, 800, 1, 6, 10, 0]
  - [9, 1.718767472692523, 0.5963289194549326, 0.5415164985101704, 0, 900, 1, 6, 10, 0]
  - [10, 1.718767472692523, 0.6658011447351386, 0.5685071627769331, 0, 1000, 1, 6, 10, 0]
  - [11, 1.718767472692523, 0.5917641961190518, 0.5660072947474556, 0, 1100, 1, 6, 10, 0]
  - [12, 1.718767472692523, 0.695886117564051, 0.597196196085474, 0, 1200, 1, 6, 10, 0]
  - [13, 1.718767472692523, 0.6888784157801482, 0.6246498751181984, 0, 1300, 1, 6, 10, 0]
  - [14, 1.718767472692523, 0.6400030637641483, 0.67079338211153, 0, 1400, 1, 6, 10, 0]
  - [15, 1.718767472692523, 0.8412608237737982, 0.6541982590817026, 0, 1500, 2, 6, 10, 0]
  - [16, 1.718767472692523, 0.7839628510309801, 0.594142251199476, 0, 1600, 2, 6, 10, 0]
  - [17, 1.718767472692523, 0.725188059694558, 0.5881457444670377, 0, 1700, 2, 6, 10, 0]
  - [18, 1.718767472692523, 0.7192174690022682, 0.5872221057944237, 0, 1800, 2, 6, 10, 0]
  - [19, 1.718767472692523, 0.9105512662046524, 0.6339248369735121, 0, 1900, 2, 6, 10, 0]
  - [20, 1.718767472692523, 0.9157450293860556, 0.6477835713041041, 0, 2000, 1, 6, 10, 0]
  - [21, 1.718767472692523, 0.8294911084224035, 0.6263759966549994, 0, 2100, 1, 6, 10, 0]
  - [22, 1.718767472692523, 0.8651868577053573, 0.6794499408612151, 0, 2200, 3, 6, 10, 0]
  - [23, 1.718767472692523, 0.9383317201505506, 0.7246602472703374, 0, 2300, 2, 6, 10, 0]
  - [24, 1.718767472692523, 1.001925822242767, 0.6596361174822415, 0, 2400, 1, 6, 10, 0]
  - [25, 1.718767472692523, 0.8219387588577771, 0.7142752660957897, 0, 2500, 2, 6, 10, 0]
  - [26, 1.718767472692523, 0.23390171166836068, 0.4353477021205144, 0, 2659, 1, 6, 10, 0]
  - [27, 1.718767472692523, 0.37233564371812095, 0.40760083644013057, 0, 2700, 1, 6, 10, 0]
  - [28, 1.718767472692523, 0.34734047761992914, 0.4348396233639059, 0, 2800, 1, 6, 10, 0]
  - [29, 1.718767472692523, 0.4473474904559025, 0.4475981449017261, 0, 2900, 1, 6, 10, 0]
  - [30, 1.718767472692523, 0.4687635202580407, 0.4590800711704621, 0, 3000, 1, 6, 10, 0]
  - [31, 1.718767472692523, 0.4902355584336474, 0.4920444730240578, 0, 3100, 1, 6, 10, 0]
  - [32, 1.718767472692523, 0.4945753560870372, 0.47639907633776246, 0, 3200, 1, 6, 10, 0]
  - [33, 1.718767472692523, 0.6142833102111649, 0.49354218936895045, 0, 3300, 1, 6, 10, 0]
  - [34, 1.718767472692523, 0.6199781861216739, 0.4798749883995271, 0, 3400, 1, 6, 10, 0]
  - [35, 1.718767472692523, 0.6211007516757308, 0.5241933377019334, 0, 3500, 1, 6, 10, 0]
  - [36, 1.718767472692523, 0.6827515756254428, 0.5726165822343687, 0, 3600, 1, 6, 10, 0]
  - [37, 1.718767472692523, 0.6324821024267285, 0.5283308522869493, 0, 3700, 1, 6, 10, 0]
  - [38, 1.718767472692523, 0.5668615922914857, 0.5070615472672161, 0, 3800, 1, 6, 10, 0]
  - [39, 1.718767472692523, 0.5205665898385456, 0.5094115382029201, 0, 3900, 1, 6, 10, 0]
  - [40, 1.718767472692523, 0.6299099986659522, 0.5506494057248613, 0, 4000, 1, 6, 10, 0]
  - [41, 1.718767472692523, 0.6539493426972123, 0.5903501458055945, 0, 4100, 1, 6, 10, 0]
  - [42, 1.718767472692523, 0.6164345227716757, 0.6044506364387334, 0, 4200, 1, 6, 10, 0]
  - [43, 1.718767472692523, 0.7364863549896095, 0.600707908114383, 0, 4300, 2, 6, 10, 0]
  - [44, 1.718767472692523, 0.6736604590752069, 0.5167762940001122, 0, 4400, 1, 6, 10, 0]
  - [45, 1.718767472692523, 0.7887207499978799, 0.5789184747359875, 0, 4500, 1, 6, 10, 0]
  - [46, 1.718767472692523, 0.7177902033878152, 0.6263651302889334, 0, 4600, 1, 6, 10, 0]
  - [47, 1.718767472692523, 0.806156702830659, 0.6135411821779327, 0, 4700, 1, 6, 10.02, 0.02]
  - [48, 1.718767472692523, 0.798684296766904, 0.7033989039719171, 0, 4800, 1, 6, 10, 0]
  - [49, 1.718767472692523, 0.8983989157534896, 0.6741687592599308, 0, 4900, 1, 6, 10, 0]
  - [50, 1.718767472692523, 0.8111440423465476, 0.6706105326561488, 0, 5000, 1, 6, 10, 0]
  - [51, 1.718767472692523, 0.7975907359443969, 0.6665190151780059, 0, 5100, 1, 6, 10, 0]
  - [52, 1.718767472692523, 0.7595097325206172, 0.624702001108421, 0, 5200, 1, 6, 10, 0]
  - [53, 1.718767472692523, 0.7734941493365421, 0.6419520661380231, 0, 5300, 1, 6, 10, 0]
  - [54, 1.718767472692523, 0.8939617828135252, 0.7237867175536516, 0, 5400, 1, 6, 10, 0]
  - [55, 1.718767472692523, 0.7559373356465469, 0.7042428960530226, 0, 5500, 1, 6, 10, 0]
  - [56, 1.718767472692523, 0.9223549436049643, 0.6788147738137825, 0, 5600, 2, 6, 10, 0]
  - [57, 1.718767472692523, 0.9086430913916843, 0.6786166557129244, 0, 5700, 1, 6, 10, 0]
  - [58, 1.718767472692523, 0.7680365112602772, 0.6735132979876122, 0, 5800, 1, 6, 10, 0]
  - [59, 1.718767472692523, 0.8689658474960743, 0.7088262342592554, 0, 5900, 1, 6, 10, 0]
  - [60, 1.718767472692523, 0.9022011945767586, 0.7073939123148331, 0, 6000, 1, 6, 10, 0]
  - [61, 1.718767472692523, 0.9195824022024323, 0.6988883084517166, 0, 6100, 1, 6, 10.01, 0.01]
  - [62, 1.718767472692523, 0.8824969340831785, 0.6688372263242903, 0, 6200, 1, 6, 10, 0]
  - [63, 1.718767472692523, 0.8791012358910656, 0.6488795173712048, 0, 6300, 2, 6, 10, 0]
  - [64, 1.718767472692523, 0.6526221370377877, 0.5571879835757754, 0, 6400, 2, 6, 10, 0]
  - [65, 1.718767472692523, 0.6243887677419537, 0.6249110817870283, 0, 6500, 3, 6, 10, 0]
  - [66, 1.718767472692523, 0.599817582281993, 0.5313836520102231, 0, 6600, 2, 6, 10, 0]
  - [67, 1.718767472692523, 0.7079920119539324, 0.5933660221009999, 0, 6700, 4, 6, 10, 0]
  - [68, 1.718767472692523, 0.9277039789742426, 0.6080364764492401, 0, 6800, 3, 6, 10, 0]
  - [69, 1.718767472692523, 0.8984982140355531, 0.6358739990251094, 0, 6900, 3, 6, 10.01, 0.01]
  - [70, 1.718767472692523, 0.70000054621036, 0.5837949185065806, 0, 7000, 2, 6, 10.28, 0.28]
  - [71, 1.718767472692523, 0.7249620998718862, 0.6441877239569387, 0, 7100, 3, 6, 10.08, 0.13]
  - [72, 1.718767472692523, 0.6727543891782446, 0.5646968841773975, 0, 7200, 1, 6, 10.1, 0.08]
  - [73, 1.718767472692523, 0.7220814220812071, 0.6016235014058233, 0, 7300, 1, 6, 10.06, 0.03]
  - [74, 1.718767472692523, 0.6479035571772994, 0.5963026794733638, 0, 7400, 1, 6, 10.22, 0.11]
  - [75, 1.718767472692523, 0.7877644537537012, 0.6237531607121828, 0, 7500, 2, 6, 10.26, 0.13]
  - [76, 1.718767472692523, 0.6194762085744208, 0.49196310993380926, 0, 7600, 3, 6, 10.04, 0.02]
  - [77, 1.718767472692523, 0.6682054704974522, 0.5353069020539196, 0, 7700, 4, 6, 10, 0]
  - [78, 1.718767472692523, 0.8006977770118356, 0.5878642286878978, 0, 7800, 3, 6, 10, 0]
  - [79, 1.718767472692523, 0.8738312720536119, 0.6140836523057925, 0, 7900, 2, 6, 10, 0]
  - [80, 1.718767472692523, 0.9297054036486299, 0.6762078195127633, 0, 8000, 1, 6, 10, 0]
  - [81, 1.718767472692523, 0.8975638914825907, 0.6466990371539078, 0, 8100, 1, 6, 10, 0]
  - [82, 1.718767472692523, 0.8212107844937124, 0.6926388767812418, 0, 8200, 1, 6, 10, 0]
  - [83, 1.718767472692523, 0.7044383902480535, 0.6463210838429155, 0, 8300, 1, 6, 10, 0]
  - [84, 1.718767472692523, 0.6933833208767081, 0.6939762244964026, 0, 8400, 1, 6, 10, 0]
  - [85, 1.718767472692523, 0.910164359891441, 0.6822904877976991, 0, 8500, 1, 6, 10, 0]
  - [86, 1.718767472692523, 0.8688287365102484, 0.6820649790626432, 0, 8600, 1, 6, 10, 0]
  - [87, 1.718767472692523, 0.9011459921291253, 0.6725306196281517, 0, 8700, 1, 6, 10, 0]
  - [88, 1.718767472692523, 0.8129657077540431, 0.6588714367389112, 0, 8800, 1, 6, 10, 0]
  - [89, 1.718767472692523, 0.7784195024874098, 0.6390327537150619, 0, 8900, 2, 6, 10, 0]
  - [90, 1.718767472692523, 0.7173981975045206, 0.6762670110545667, 0, 9000, 2, 6, 10, 0]
  - [91, 1.718767472692523, 0.6794535060651177, 0.6086806708839417, 0, 9100, 1, 6, 10, 0]
  - [92, 1.718767472692523, 0.660956280393455, 0.6030736158817708, 0, 9200, 2, 6, 10, 0]
  - [93, 1.718767472692523, 0.4892562773099389, 0.6454384916946784, 0, 9300, 2, 6, 10, 0]
  - [94, 1.718767472692523, 0.49931584510255517, 0.6376276445010199, 0, 9400, 2, 6, 10, 0]
  - [95, 1.718767472692523, 0.46146353140855045, 0.5150506163251843, 0, 9500, 2, 6, 10, 0]
  - [96, 1.718767472692523, 0.5526172839559947, 0.5616589868466442, 0, 9600, 1, 6, 10, 0]
  - [97, 1.718767472692523, 0.4460879408913537, 0.5086047354055054, 0, 9700, 1, 6, 10, 0]
  - [98, 1.718767472692523, 0.5448421021463091, 0.5621159844972613, 0, 9800, 2, 6, 10, 0]
  - [99, 1.718767472692523, 0.6764710281373212, 0.5444802540514333, 0, 9900, 2, 6, 10, 0]
# checksum 48c53860dd537718
