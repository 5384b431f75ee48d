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

rng: 4753144612806894732 13043394230175228670 5964778747800821815 13617253265765468548 16428540906344364914 660480457444217510 11529504875311887923 2823244695911282949 4701289042047258743 6933489069593021038 3503053417516241489 8600780080229944867 12375678323328132922 3196928318507669924 1228307689902118424 14742456542283769468 1275894377969928281 17705519539679781819 15669908503796439800 5572751262318838539 10422072541577815748 4298980065406887282 8376949343670692806 11495879696347435597 7124032136494063699 7050224347682999957 4504240184411750833 13873369848732762849 2621775519119901620 8234672621622414166 8621191501439062356 5918200039933050633 10899440018887123462 5917584916526948754 17118200334562026947 11236728349026950259 4636407999130925442 16077415578652118723 10515720189759943263 4887075827625581462 14372461450325999840 1023912371417040206 17267124525465362196 16209286936678806240 1748696692041125880 17751916051268995957 13349486224432200249 2914462116701703110 1459609971681133603 4049917514783231708 17098491139565221355 15941017577751438352 15617626237182429241 2767081126765971396 4137749949726163546 5324861576258575761 15578597729177250681 2202771753631107741 2265970487728789607 4574411237591993621 8927221249223057446 819767980979367476 12393247528580057990 17614400660134857706 13392997913511408530 17628418085197789686 16976436918538592208 824148824644687401 762831813925516085 2698001499197646028 14359511572578331321 7113372195002871859 1844590613183748756 8467126310379311835 4729796369511111110 9984480784992281122 3084070839349671861 6036734954157919380 7348727876473981879 13563221027372910495 4484272749637116633 14638798644940171257 13808000169938489054 4472230660466097392 9610288150791099232 14367972076520399355 1356627900122511837 5941508943869873093 13680401473300174508 11924091259953349225 16148625133338276563 600674976229499691 7852350866348741314 16435941953148072528 10510478080881293836 15022192285531051414 9181330076628963430 3749931232951987002 1269617203771226128 6399926576443922458 15696478326075556104 14216679465932087648 4222433853227802562 13679367006825958502 4168876928660039906 83586572317617302 5921919314757219004 17909839687216689131 12791699024057021942 1306151398349778790 2878985967573194814 6231044985114303881 18140687750545654586 10632259810408431011 16150123575997077952 2163753957111622590 2992519039296361150 2930980673306751808 16905805919293455438 16770028949728379182 15483482381223924978 17462668968592746689 7877340857986223237 5284167075826403599 5754813170925025023 15413856032256007200 15778641175576854948 14696408419290590034 18042193916345464545 1569983165465233659 2579266359087346856 15176471591367978935 8306752604586878264 11297780637895094423 14471612584822811670 16908736812866457403 9779102597648566601 15859300688886019795 3233113799299924011 15183717637598681443 8399470193034887411 12593773598338356832 2190308389397750564 8320593255364691058 5062646159223461747 16629088804971457326 7002792787553327736 9822711987782121956 13144252848972863655 2791468309894241494 6963647977164999963 17633062567594566496 5326843408260752227 4980471588703170335 1586157454003197746 5115212761177069217 2988031107377769018 15631737621271300065 11518429851281209137 6931766860765601525 244699805782678568 16839254196661140164 2042021000234440605 6542354082361987614 4846199163031862053 9233134369406149544 17283657033232667838 6292369258788831763 13597831447975561780 10683572028713372755 1834966117573544760 11679510296554561506 6218924159826767477 18111928901064844383 5241131183311159797 14229159805855046981 7771866132606583742 10994164711223884033 4683423654459155853 14627344974329483543 9715530709348471281 12282171148177778589 5508807385339239429 17382971260659798218 4193463054284812329 16159748918803751659 16315077685571895468 15243842781710454950 1630810760129216112 7526880330310182600 16000856916347531526 6362814401354098717 804261891353481354 12866627978655935517 16437935030537942213 17595135243759610136 2473528659499264316 712098758390361872 14679014942389589005 11503577272289238378 2126086572302395673 2839425292404485651 4098298270123499368 4434434416482377566 17462750886695412891 10051891048014725276 15194087765005888734 7703101014184807604 11051312692398960687 8158750323597308702 16177188857976247723 9661943863133794548 16721040890496435695 15010546476100639129 12025869642432532495 16838297714285870320 14054676218253278517 12562100883847458560 7758007603998862726 16661316312150385894 8723759247540030849 17085617000378064135 2912318997748946691 11662402476136961730 9050930605213115962 2054401571380165506 12303031691518834701 12535523743224975 5024398163595688151 982579113104253750 15414353188212498499 10648386963073700742 11064993242661313899 10452191888166492388 16950600558787518826 6327681078967840114 16340013261979337766 18122290082066866357 4585645428547825392 12717903162828070888 9019408007490214978 18196689614572525884 6235517586662206700 10085470469780142849 6831462060892733164 15195068809832288642 15963823812551143289 7525888492604890667 11587421089119048791 3851809711199221046 2331166656682596606 11225134105388228158 17260547090058471560 1709950815378396222 9672860197416099636 1275616343952295931 564526375807658812 13463720096091271538 6730548432012175138 4509210810818718303 9638108843994174064 15221919636907646606 2445966846595094508 12182726678229023743 7008475786554165050 17573045777432292136 1442408075687095564 15962285930029381417 14769092555560235349 145903039386467284 5178409936397819750 10217326976391102460 4919540461096858171 15553115480293883123 3277677687864443532 11334827520274220183 8889077537158397174 12167136112009314677 12540824951743472804 4024083580283159273 9917099571261485597 7280237282146673053 17242442019839386371 2625561469593556470 13587354792071676780 5532729156064672421 15750880858537393640 2337327212729280511 3904311737585062433 5140256485558919530 12271566264128491048 16993690023225494879 5687148964234687900 8418237479037837589 17695008681589091479 13837058053385462096 9503726885912179622 7929382554559074871 7764035853421314471 6759252720335359296 10784279566018250240 18138091979321271963 15391894066815331112 11855741647654012293 17616542740189019425 8685617835797210811 6790910325067947559 10739834631951668768 9391801986396450928 7978121505552369875 13178934821618266386 1294378800870868199 312
next_genome_id: 10100
next_species_id: 41
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 10, 16], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 9, 14], [4, 5, 4], [4, 6, 9], [4, 12, 20], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 6, 7], [1, 5, 10], [1, 6, 11], [2, 6, 8], [3, 5, 9], [4, 5, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9169656639821695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8497421166738168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7601073443281366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1238334307419646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3588200801466384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16017409996208581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36544081372479864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9169656639821695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5176402738697403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49038771473913045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1238334307419646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3588200801466384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.681477400301536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16017409996208581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36544081372479864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.626052945406312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05967421517644422, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8175896666123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8462670307865419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28845571665595826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22659212815383262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843534382420127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11511999304506637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19562754825457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.146896367131671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16345146484254114, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.531774930798214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1682637239591562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2425027159031783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2455804896309024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3427638529083232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4457145136150513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.49239067377952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15094176247814511, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8838644326835623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5818194794576397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5462514135599208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.331017870159347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.787708513393484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09007236193112513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.082617929045376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.269242354023012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.292395857176639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5893637332637185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.170529308433654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7235291005853828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08229137426272731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6943292899488516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06768731343363815, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4935554393886576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7570897897492737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8495886064166934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41493624366686266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.695436319860613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.276047497938948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.000888887056817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10688818572369962, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8175896666123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6521794930879916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2247063238080873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9473293190607217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3497095893744193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26041984487531045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03604938978145311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.49239067377952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01171915106686744, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.549282225832567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9997659347743181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3212939442718004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1918786984507837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6606863212348544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.007197884897278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27433649589111636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4753087166296972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.931718821192343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6952260200711542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9390430101325017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5893637332637185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9566267620166182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01801479941360276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6943292899488516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.549282225832567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2888218099735762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3212939442718004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9566267620166182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7933313996073825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.823217448909964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4404600083687535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2922541474707088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34488111212283473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0866291764619065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.331017870159347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.464220233157324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35840849341314485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2116233094771516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.226802688743726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8462670307865419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7002695330837754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.480432407485005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.767584585894866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08229137426272731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.598417057508309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9544282353287599, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11350433927838532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9957615271100266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.785941462039276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5981824748824045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18034901593897176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.082617929045376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9679835067932291, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7570897897492737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8495886064166934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19515293153487095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.629343177735147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.833294639595341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.531774930798214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.237862607095464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06567529946853629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5260183756401442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.354804461823264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1450002420045521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.146896367131671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4811070163682008, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.053551779548425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6602030247269273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.021540975041152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.308872041751535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04875924287866651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1199222351252236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.6483466944931755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.723473809468866, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4184566379912313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.365828023890015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8495886064166934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34422844990132717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.746042098900318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.627282753528961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6860512077807747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9784230094980075, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.269242354023012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7838530232449035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5893637332637185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.695436319860613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6943292899488516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9298278409001104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42435339224813706, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.715971771176444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7838530232449035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5893637332637185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.128112158996945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4753087166296972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06768731343363815, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4935554393886576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3212939442718004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4683844512080575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.695436319860613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.856118478451761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2143690616777592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9298278409001104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42435339224813706, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.535919907266432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7570897897492737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8495886064166934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22659212815383262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843534382420127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8278942193424061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6602030247269273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5748220120079948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6606863212348544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.685474546267306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08229137426272731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.414799098917215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3481409583542248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.823119375324194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.021540975041152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04875924287866651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36541278831011925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.598417057508309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.705725716610007, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9169656639821695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8497421166738168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.537017623075322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.595294876374864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9300213160970703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16017409996208581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.531774930798214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.237862607095464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3308668298224262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.79511235189615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3427638529083232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26041984487531045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8471223895973421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8682900312955635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3552753174817725, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48543598616200656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5075384331093874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5865267646129588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6606863212348544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3427638529083232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26041984487531045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2827348524530986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.753488466771901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3552753174817725, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8175896666123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.100368511541122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28845571665595826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3820784320197484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07063161623811087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19562754825457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9298278409001104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25969117954439025, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8175896666123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8462670307865419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28845571665595826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5260183756401442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.138979333819649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11511999304506637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13193845839701893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6654388539667797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2922541474707088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5818194794576397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9566267620166182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09007236193112513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.598417057508309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.12972120829177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7570897897492737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7838530232449035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5893637332637185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843534382420127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08229137426272731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26418044587091105, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.785941462039276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8046112566733004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.5160215923741545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01801479941360276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.598417057508309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6952260200711542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5818194794576397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.874560007513388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.572336583733118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01801479941360276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.056940288060194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.541093105331503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4935554393886576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5866182190128404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3212939442718004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3820784320197484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.695436319860613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5930466501537583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9298278409001104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42435339224813706, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8667337096036496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5176402738697403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.511325237434693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19515293153487095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.021540975041152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.476493092861147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292719440428431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1199222351252236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3227297325893534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1283320108084602, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4404600083687535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8838644326835623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5818194794576397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7251091777823333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.331017870159347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.464220233157324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5862739750910889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.598417057508309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9169656639821695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8497421166738168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1083330394249447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1238334307419646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3588200801466384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16017409996208581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36544081372479864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4935554393886576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.531774930798214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3212939442718004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3308668298224262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.296310988374525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3427638529083232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26041984487531045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2143690616777592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.49239067377952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.572856827923533, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1789712013851896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20380092659440852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49095479512934315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6434731770369069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24226296164637995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8462670307865419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9351527243046043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3018425644793763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.308872041751535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08229137426272731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8934546721494243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.723473809468866, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4184566379912313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6260295663407414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8495886064166934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843534382420127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.170749539236592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01801479941360276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.0123843637639665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5878618283214866, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8175896666123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8462670307865419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5566753905951831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24182246395426465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.190172043314075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11511999304506637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19562754825457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.146896367131671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1176264572690029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.785941462039276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.438988762326929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9566267620166182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01801479941360276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9298278409001104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.269242354023012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7838530232449035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8400139305705664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.6259336472827135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2143690616777592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.236109533285728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06768731343363815, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3611321248730333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.488199218219752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7601073443281366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4814589876315681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3588200801466384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.19639258796393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36544081372479864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.718169614112833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.166791599138609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8905872249394347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8495886064166934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2941256461161132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5260183756401442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.354804461823264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06194902311789641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.468034899880576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2567903401137124, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.771900642340096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6602030247269273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3018425644793763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.940809213275476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08229137426272731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.12991260466463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.723473809468866, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6952260200711542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5561295647520392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.785941462039276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28787837346124756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.5319561588078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23508490733349952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358959514298375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2013243803608487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.0235189089121235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.705725716610007, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.091572222086776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9997659347743181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7943098540534522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6864087958270754, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6606863212348544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.007197884897278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9975450739668901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.006265486602246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.848701118555031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0719102175411736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05145590870347816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9566267620166182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.681477400301536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04875924287866651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1199222351252236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2466135101942863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2922541474707088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5818194794576397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24196455073605092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.035320811248525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.259502429563802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8342092130082362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1940363573116721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.998901175449817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6952260200711542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2922541474707088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.785941462039276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1238334307419646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9566267620166182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.229140550400538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7561904871964458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.269242354023012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8816854934859717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4131262273881164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7255811598445919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.595294876374864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8400038062584831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0327460983556752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2221472184975735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.598417057508309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6970093635976764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8497421166738168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7601073443281366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5462514135599208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.331017870159347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3487901624988108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24226296164637995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.082617929045376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4184566379912313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7570897897492737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3700664908881868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3820784320197484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843534382420127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9510682282340857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9298278409001104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1716724674732717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2200663678178252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3200679698257796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25087040711698794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029918994165977986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1716724674732717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7694643596804625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2404626965490118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6266661539993006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029918994165977986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7397865981391343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9183069281307392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.589481530214566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901331341649334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32500599363942356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4870142603401293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.908545803092858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2200663678178252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.703638199448876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2556908484665137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.124839761207277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32500599363942356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9456660889945849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0436942340689233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3200679698257796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8299127463678795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8146793703168004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32500599363942356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8199682528050498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2437859655777942, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.16047732585265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0482091629820602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1327839539715496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32500599363942356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.908545803092858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9424323476055287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2404626965490118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544052232725291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5112602746470299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.908545803092858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1551646300465457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.589481530214566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8010574925299716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7955477716391984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.124839761207277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544052232725291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5447179845009416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6741399286332439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1716724674732717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7044123027938352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0154098511815164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4902910055236487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25087040711698794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029918994165977986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5308568541615775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4866994868630437, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.597738040175713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2200663678178252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3200679698257796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25087040711698794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.009691562717329294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8754370127660448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2071946088706458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7397865981391343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9644566975381383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7955477716391984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0903274971805978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3353198161191173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5447179845009416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1716724674732717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2200663678178252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2404626965490118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.440949661321261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2253396561855434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544052232725291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8935477016682618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31198171517810436, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013024981954479875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2200663678178252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8932954892540925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6120898770049221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33595192241242283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.009178045473813401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7362203872739275, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7397865981391343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4670672231773078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1640443650396528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9456660889945849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6332506580683024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32500599363942356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5948220326762824, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.908545803092858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8090532921708053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3651447665921149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544052232725291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5447179845009416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14588787455877475, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.295810801402222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886407618688741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0952804464014774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544052232725291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5447179845009416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41394144401661687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5202195076508835, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36008866665060596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7615337290602704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9019353843993881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3203890198370156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3008342805887718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.252335134912251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2863400308976374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8327750140766768, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.118370056525703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4732463279135998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5321576548476354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.586183085779467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0029660874952970318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24713715219330643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7182820808479125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06074789191583546, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4915598482904806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23509339790817194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5890456726957363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4487234609497528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6154177968848873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.068477749393034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6071002479466885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8859554928295785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09511192714683869, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6208661547204986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.663785312240477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24825152866857728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974680734339979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2813590108688465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6964697936011743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.455372658671459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.024804257296555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.025991257547253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4609718949974977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06397969304257894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659679785332864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210429615664995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.562986786947647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2354810997863066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.685716906668433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7060001318854195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9092988941274388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.109747254341033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10319947172791129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0999614945248655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08215500728770253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.5655258437117086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.162315049081042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4155657375627744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03771520641713069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3837785023433901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.536970815573385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2262223062767825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7025614166053789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9352281885238659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5017609187764889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.521808264610821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.728772421416152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.348135905886401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01753196144785707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.609396870071787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7212123519672202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6370863559101094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.751952086634985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5766218572420996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9709774479396396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4163314516442712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.07330704200747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6199432453170776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2096204695190384, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5293414762694635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6940881554009626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8613970858054643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.227539944786617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0741857455538551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.064842019497887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0941539884705973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.957500969434063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5646654495717671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.715432066420369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5855187300331215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8570007910751597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37338639546655855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06570581277553106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.016163963231942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.481558213185252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7094518799003429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1952706746230749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8958919740484781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.7401670769507085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.531395287467096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023896912642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11328875623174162, enabled: true}
species:
  - id: 36
    best_fitness: 4.44301144564694
    last_improved: 88
    created: 88
    members: [10000, 10001, 10003, 10006, 10007, 10008, 10009, 10011, 10013, 10014, 10015, 10017, 10020, 10021, 10022, 10023, 10024, 10026, 10027, 10028, 10029, 10034, 10035, 10036, 10039, 10040, 10041, 10044, 10045, 10048, 10051, 10053, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10095, 10096]
    representative:
      id: 9903
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.263970517782335, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0963864710319127, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9667141540562834, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4365646342846865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.10848620539171364, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.18034901593897176, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.635072046407672, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5382215428044783, enabled: true}
  - id: 38
    best_fitness: 0.8431046471511483
    last_improved: 99
    created: 97
    members: [10038, 10074, 10076, 10098]
    representative:
      id: 9972
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6778754023409492, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5789493280319267, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.088791774641955, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1368746092216147, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.238074270775999, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8289580701274535, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.32500599363942356, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4206610778029025, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6725027700327664, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.04130845593430327, enabled: true}
  - id: 39
    best_fitness: 0.47277650719745223
    last_improved: 99
    created: 99
    members: [10002, 10010, 10016, 10031, 10033, 10046, 10049, 10054, 10072, 10073, 10075, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10097, 10099]
    representative:
      id: 9911
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.0446443452133827, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06943303249964716, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5034709044501602, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.1378081943986653, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -5.134484711010468, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.064475920590566, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0784487789994763, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.01513583877067, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8076234655378083, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3194142757593879, enabled: true}
  - id: 40
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10004, 10005, 10012, 10018, 10019, 10025, 10030, 10032, 10037, 10042, 10043, 10047, 10050, 10052]
    representative:
      id: 10004
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3509816301125785, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8838644326835623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5818194794576397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5462514135599208, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.331017870159347, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.787708513393484, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09007236193112513, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1329242795395058, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.082617929045376, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5978755959243622, enabled: true}
champion:
  fitness: 4.44301144564694
  generation: 68
  genome:
    id: 6849
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9169656639821695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8497421166738168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7601073443281366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1238334307419646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3588200801466384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16017409996208581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36544081372479864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
history:
  - [0, 0.5671146205140947, 0.015085885358602674, 0.08615716774306267, 0, 93, 1, 6, 10, 0]
  - [1, 0.8061788076161993, 0.06274387092194701, 0.17321047159070047, 0, 163, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.21075597016681297, 0.3077440290327242, 0, 242, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.29025510388039694, 0.36334780907715103, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.37329332590755804, 0.39351437385492666, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.47341883370277205, 0.4939139277258756, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.5482069158071505, 0.47716594276776136, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.5861626983575465, 0.4880858254021517, 0, 700, 1, 6, 10, 0]
  - [8, 1.6898265817498626, 0.49185323328892566, 0.482360576573667, 0, 800, 2, 6, 10, 0]
  - [9, 1.6898265817498626, 0.5734295556960383, 0.4419992751904537, 0, 900, 1, 6, 10, 0]
  - [10, 1.6898265817498626, 0.6085366506593926, 0.5036131197225994, 0, 1000, 2, 6, 10, 0]
  - [11, 1.6898265817498626, 0.7666252833245869, 0.65073640842079, 0, 1100, 2, 6, 10, 0]
  - [12, 1.6898265817498626, 0.6741426614902936, 0.5974019049162834, 0, 1200, 2, 6, 10.01, 0.01]
  - [13, 1.6898265817498626, 0.5078988183639269, 0.560969523569883, 0, 1300, 1, 6, 10, 0]
  - [14, 1.6898265817498626, 0.5799613399548763, 0.5397509357635498, 0, 1400, 1, 6, 10, 0]
  - [15, 1.6898265817498626, 0.5349079083103233, 0.5506736363408278, 0, 1500, 2, 6, 10, 0]
  - [16, 1.6898265817498626, 0.34127128218309793, 0.4615760793551558, 0, 1600, 2, 6, 10, 0]
  - [17, 1.6898265817498626, 0.5221137429909058, 0.5423172767194437, 0, 1700, 2, 6, 10, 0]
  - [18, 1.6898265817498626, 0.4875606613869614, 0.5544357664117642, 0, 1800, 2, 6, 10, 0]
  - [19, 1.6898265817498626, 0.5407057165512471, 0.5724580339657649, 0, 1900, 2, 6, 10, 0]
  - [20, 1.6898265817498626, 0.6094768628190507, 0.5823892558714441, 0, 2000, 2, 6, 10, 0]
  - [21, 1.6898265817498626, 0.6010707082341683, 0.6079179878054599, 0, 2100, 2, 6, 10, 0]
  - [22, 1.6898265817498626, 0.6139672111930934, 0.6075540928013665, 0, 2200, 2, 6, 10, 0]
  - [23, 1.6898265817498626, 0.7772396885352313, 0.6766935338844717, 0, 2300, 3, 6, 10, 0]
  - [24, 1.6898265817498626, 0.6590974780640394, 0.6163419632858166, 0, 2400, 2, 6, 10, 0]
  - [25, 1.6898265817498626, 0.6454034482346855, 0.6264121406490917, 0, 2500, 2, 6, 10, 0]
  - [26, 1.6898265817498626, 0.6509204041598463, 0.6385268877568502, 0, 2600, 3, 6, 10, 0]
  - [27, 1.6898265817498626, 0.6789470226553767, 0.619702985512998, 0, 2700, 3, 6, 10, 0]
  - [28, 1.6898265817498626, 0.8415805464314606, 0.6281941370074863, 0, 2800, 2, 6, 10.01, 0.01]
  - [29, 1.6898265817498626, 0.700202036104149, 0.6653021448857442, 0, 2900, 3, 6, 10, 0]
  - [30, 1.6898265817498626, 0.7250945031956397, 0.6586788651341975, 0, 3000, 2, 6, 10, 0]
  - [31, 1.6898265817498626, 0.8847527141423984, 0.6666842989608588, 0, 3100, 2, 6, 10.01, 0.01]
  - [32, 1.6898265817498626, 0.6128546987662049, 0.5719540611542295, 0, 3200, 2, 6, 10, 0]
  - [33, 1.6898265817498626, 0.6360664847974402, 0.5336420919630813, 0, 3300, 1, 6, 10, 0]
  - [34, 1.6898265817498626, 0.676555447706822, 0.5841956572986784, 0, 3400, 3, 6, 10, 0]
  - [35, 1.6898265817498626, 0.7982067351004959, 0.6309213928834604, 0, 3500, 3, 6, 10, 0]
  - [36, 1.6898265817498626, 0.8872553123588858, 0.6794138386962323, 0, 3600, 2, 6, 10, 0]
  - [37, 1.6898265817498626, 0.6810370161712698, 0.6331728760923174, 0, 3700, 3, 6, 10, 0]
  - [38, 1.6898265817498626, 1.059980879917449, 0.6659932499991683, 0, 3800, 3, 6, 10, 0]
  - [39, 1.6898265817498626, 0.6561204951565007, 0.5660878688733797, 0, 3900, 4, 6, 10, 0]
  - [40, 1.6898265817498626, 0.8062978763071916, 0.5866127595691638, 0, 4000, 2, 6, 10, 0]
  - [41, 1.6898265817498626, 0.5933329861750319, 0.5813572257537161, 0, 4100, 3, 6, 10, 0]
  - [42, 1.6898265817498626, 0.8360014068115451, 0.6029990782419116, 0, 4200, 3, 6, 10, 0]
  - [43, 1.6898265817498626, 0.7838524679529829, 0.614065048509858, 0, 4300, 4, 6, 10.01, 0.01]
  - [44, 1.6898265817498626, 0.8358665399049727, 0.6031683277699993, 0, 4400, 4, 6, 10, 0]
  - [45, 1.6898265817498626, 0.7430674428129141, 0.5697813194010456, 0, 4500, 4, 6, 10, 0]
  - [46, 2.791481595490835, 0.8570525313437295, 0.6791156553446726, 0, 4684, 4, 6, 10, 0]
  - [47, 2.791481595490835, 0.7959632871709956, 0.6642618917237225, 0, 4736, 5, 6, 10, 0]
  - [48, 2.791481595490835, 0.842087440500795, 0.7115235181675752, 0, 4800, 3, 6, 10, 0]
  - [49, 2.791481595490835, 0.8059153856189778, 0.6514671630175238, 0, 4900, 2, 6, 10, 0]
  - [50, 2.791481595490835, 0.6516592637080588, 0.6393408170098104, 0, 5000, 4, 6, 10, 0]
  - [51, 2.791481595490835, 0.5464974428946596, 0.6280272313762433, 0, 5134, 4, 6, 10.01, 0.01]
  - [52, 2.791481595490835, 0.5772545695805309, 0.6567679647925555, 0, 5200, 4, 6, 10, 0]
  - [53, 2.791481595490835, 0.6728002038053269, 0.5993938516725263, 0, 5300, 4, 6, 10, 0]
  - [54, 2.791481595490835, 0.6724722820155205, 0.5732964763357069, 0, 5400, 6, 6, 10, 0]
  - [55, 2.791481595490835, 0.6864639984279256, 0.6152781404033302, 0, 5500, 7, 6, 10, 0]
  - [56, 2.791481595490835, 0.7127151297765405, 0.6656253561255262, 0, 5600, 8, 6, 10, 0]
  - [57, 2.791481595490835, 0.7213747635158935, 0.6270552807500128, 0, 5700, 4, 6, 10, 0]
  - [58, 2.791481595490835, 0.7873946827282401, 0.642976584154644, 0, 5800, 5, 6, 10, 0]
  - [59, 2.791481595490835, 0.870158408057803, 0.6387737355465669, 0, 5983, 4, 6, 10, 0]
  - [60, 2.791481595490835, 0.8081211196827914, 0.6198572673781985, 0, 6000, 4, 6, 10, 0]
  - [61, 2.791481595490835, 0.8430514802959455, 0.6637885301824868, 0, 6170, 5, 6, 10, 0]
  - [62, 2.791481595490835, 0.7855243875204897, 0.6498967250766785, 0, 6252, 5, 6, 10, 0]
  - [63, 2.791481595490835, 0.788480697616128, 0.6691584659713377, 0, 6361, 5, 6, 10, 0]
  - [64, 2.791481595490835, 0.7883837642685045, 0.6749304511791289, 0, 6434, 3, 6, 10, 0]
  - [65, 2.791481595490835, 0.6773422306044552, 0.6592401260918984, 0, 6500, 3, 6, 10, 0]
  - [66, 2.791481595490835, 0.8895127119335053, 0.6400165511272918, 0, 6600, 2, 6, 10, 0]
  - [67, 2.791481595490835, 0.7478089932324715, 0.6578992742633031, 0, 6700, 2, 6, 10, 0]
  - [68, 4.44301144564694, 0.7918332998149331, 0.747109082781609, 0, 6849, 2, 6, 10, 0]
  - [69, 4.44301144564694, 0.8057645653892785, 0.7391678815308406, 0, 6900, 1, 6, 10.01, 0.01]
  - [70, 4.44301144564694, 0.7852770843764353, 0.7838856207466774, 0, 7000, 1, 6, 10, 0]
  - [71, 4.44301144564694, 0.8571814972048812, 0.7404794381413603, 0, 7100, 2, 6, 10, 0]
  - [72, 4.44301144564694, 0.8703156038179121, 0.6808789773973303, 0, 7200, 2, 6, 10, 0]
  - [73, 4.44301144564694, 0.6960250914908537, 0.6468869038047986, 0, 7300, 2, 6, 10, 0]
  - [74, 4.44301144564694, 0.6501165753366663, 0.6253606991609096, 0, 7400, 2, 6, 10, 0]
  - [75, 4.44301144564694, 0.7215304650071169, 0.6780125558493407, 0, 7500, 2, 6, 10, 0]
  - [76, 4.44301144564694, 0.8555426332436292, 0.6996700065787517, 0, 7600, 3, 6, 10, 0]
  - [77, 4.44301144564694, 0.6894336495970274, 0.6843128524824744, 0, 7700, 2, 6, 10, 0]
  - [78, 4.44301144564694, 0.7249341755213637, 0.6756997969630295, 0, 7800, 2, 6, 10, 0]
  - [79, 4.44301144564694, 0.6844322240547943, 0.6612477932839703, 0, 7900, 2, 6, 10, 0]
  - [80, 4.44301144564694, 0.8231481067644997, 0.7250754917163841, 0, 8000, 2, 6, 10, 0]
  - [81, 4.44301144564694, 0.8617689497066536, 0.7176839115508535, 0, 8100, 2, 6, 10, 0]
  - [82, 4.44301144564694, 0.9141898898258987, 0.6856803594506056, 0, 8200, 3, 6, 10, 0]
  - [83, 4.44301144564694, 0.9525342794399304, 0.6874630599694722, 0, 8300, 2, 6, 10, 0]
  - [84, 4.44301144564694, 0.86143945368602, 0.7108276780038055, 0, 8400, 2, 6, 10, 0]
  - [85, 4.44301144564694, 0.788983916132024, 0.8225589420142643, 0, 8500, 2, 6, 10, 0]
  - [86, 4.44301144564694, 0.8629294922261306, 0.7440610098670195, 0, 8600, 2, 6, 10, 0]
  - [87, 4.44301144564694, 0.9432969263560147, 0.7178722550392768, 0, 8700, 2, 6, 10.01, 0.01]
  - [88, 4.44301144564694, 0.7239561057419676, 0.6991952061999094, 0, 8800, 2, 6, 10.07, 0.06]
  - [89, 4.44301144564694, 0.9307210223050152, 0.7268308361151974, 0, 8900, 1, 6, 10, 0]
  - [90, 4.44301144564694, 0.9546687207979488, 0.7501153148558403, 0, 9000, 1, 6, 10, 0]
  - [91, 4.44301144564694, 1.0308741490569588, 0.8190833354772706, 0, 9100, 1, 6, 10, 0]
  - [92, 4.44301144564694, 0.8800304163907516, 0.7499984569612821, 0, 9200, 1, 6, 10, 0]
  - [93, 4.44301144564694, 0.8759723418556543, 0.710350009602799, 0, 9300, 1, 6, 10.01, 0.01]
  - [94, 4.44301144564694, 1.041197002673882, 0.7181564634243669, 0, 9400, 2, 6, 10, 0]
  - [95, 4.44301144564694, 0.9019950521942625, 0.7486680057333529, 0, 9500, 1, 6, 10, 0]
  - [96, 4.44301144564694, 0.9090661912609758, 0.73568351335181, 0, 9600, 1, 6, 10, 0]
  - [97, 4.44301144564694, 1.0296732587874464, 0.7615618898492017, 0, 9700, 2, 6, 10, 0]
  - [98, 4.44301144564694, 0.7571771595545193, 0.7723542322683099, 0, 9800, 2, 6, 10, 0]
  - [99, 4.44301144564694, 0.7145574011671321, 0.7269252133981035, 0, 9900, 3, 6, 10, 0]
# checksum 10002ddf5b9d5ccb
