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

rng: 6569038349990542920 10852954058670054150 12821873387965808331 934171614467418037 17325981976537280007 4062457026043494117 8999490197313279412 4869935565171422050 5431321791219392950 11367573385407180612 8885175477550063937 10167114679559721153 18218726376916182878 8806824992156424952 7301727938562483986 10705419024262098499 8296672755554810078 16988425316839090790 221445280545647060 7830883951659323229 16509686134748913162 17454508524713511357 16651474372646071089 10228201360543662238 7035482983109468691 6563813837406618961 4825496277108469800 1746481254249568387 8374195783302093910 10892397746424965452 2475384389136456011 4383882077384410680 13453748606557503360 16412546149584610666 3423895937605375690 17404105610472719102 2363116161631331625 10086326469197055799 9861655401611762889 9421706247935638322 8725804131797981584 7785139893115309048 616222936826722370 11608552834210457444 18198943917161507305 481742132047614187 4504077142606062139 5035262473322035923 14192296563175152508 18384870151932229034 17050936990005099161 12551629844743951769 12479075683474868445 13456368307122615991 133347137497748758 4238412158267622074 3582586958894076060 15483474237735023404 9249085993703190180 15593234418883906469 15729892154247793535 243671881083104950 9370232821598675948 1563387504403459906 7457085821735285065 4614652877123128024 12548584200201100157 4235719409964740080 17087119337023364406 14324522158187682498 13519711746320589419 816777672157089585 7784882204335070870 17200984063688365175 6306898902015220796 16309674821637384657 12627655757665336813 9818720621926977022 13268106551750790157 9550415591237870325 4206103129237066693 13015679765127833041 391279933584759989 16843316402611573705 12642028314356939922 14865136591457776725 6899565364912038461 12694274959118300427 17511316911464444923 16967457509983466043 18366382686492343504 13825625071158355073 2639779525782259426 3639297043812229355 3202501434797119269 855221208088305204 9458506493161392498 3275266663808614256 2978513088896128450 1448208501871460908 17504451529583460231 10121032276339997840 4677765447565533905 5425867923525433451 16996851594120319881 8869714740170879853 7785744288627576973 668138861256461834 4576595221139378267 5607613849416603769 4304545046433347358 13541780968677858822 8800321632057715737 10619704939177893696 5398296958083498940 2383340067223155958 3395488421734049905 7089282657066348747 14446574296790945893 2832282871949808539 15257567637214870545 6504860333312155847 3691562328519850374 15503686083105119518 8835879958928440578 6247403262520751664 3584708287294065534 10591976255245744355 14915245922996624100 11451398334996657529 3947747251443474798 9074948635258952076 5341764729106970115 2852679472668920414 9591670351203367420 10247857315599798426 11439881660809867475 13178497108344863318 17206652391065133795 2930473019541099501 12150693153055424629 9766099551920619186 14568817550702970208 9481297924529789854 18161639003653110966 13929014576437268653 16441552107845484389 4958823474769177296 3461463340368800213 10268424942905793981 5611061767253081902 16377814214417141899 15571167299944420829 15074515748819304843 10815840457768212982 17778196821608334616 12930450924926888248 4970134225235849153 15933063778846565277 18280281262796546365 12811881242002702142 9298950521321166257 2452025941059312425 3726607924801454957 16821194967684543715 11880452553123714898 6757744369609251900 82767120311040291 2113161742919843342 11317537774483606312 13265402500555973198 4196553466015493413 16901154658394833889 17238045081367064811 4260264079662355682 12058721694320462810 2221171681642574116 10242571441877062678 8320397469640195416 2181004311266971139 2696701282317532669 9510348821078815921 1242314073536104669 9137877977330077749 7470817097208813124 17275964799523012015 18285990321233279794 846417282235083046 7886956071876167946 7569105608824056952 2042537972496792334 12554624379537164765 12340501225892124757 7153326543219800634 6929145548544486152 5847111261903051878 2694952507184818386 18210741557132253040 15105650545566818777 17375981377021342930 2561573807849614434 6482411995895204058 15543910391619629562 300534233761569112 15299664466741505944 9211299138435324252 14605223601637511748 9848869190029996582 6769862602577800389 920128765824280135 7087726746796540652 4664757152710831427 15040455150214707602 14796003626763243422 17988758361816704405 2790757336738772203 14671743227236041620 6916432773552510183 12117740086218827398 6483639023923763978 1005431750904446677 13230297621233803785 114688189724813232 10913847517001829452 3281080500534516931 3722983791477083541 3847054914828167138 3694876321105021483 3991099633813158813 7887694690872591182 12382591263035584273 2119062530275599831 9753220105034456023 17024099470623064486 12382117209703720506 8281355952486537055 2871426348099239132 8245887171076925882 764642927500951861 13767631710421285703 10276688317771639452 856890472471008382 684762885460874828 10555696870455508716 212501718781152520 2126529728013031319 11948477477605581034 3903623542711150368 18298233510839723312 13215707296980645483 15334823285028371774 17645102573402356670 8167706910169740106 8750176524397626056 6481173161083613527 3026462616238819075 13749626074795640447 10450396113611886381 9259494126076053274 14572538959131503508 13477499521092267775 5659961396423094844 1053294813991874209 8127049668488170403 6922074808057638907 10240022395796042816 9951871972483865378 11406338410866116065 2661614548948826397 5513438348073571803 8004057719559697930 16264982477048729707 290971571430059494 10588499678824970247 5451888557979084520 3543855737116838228 1219831848952287035 1422868959674255611 3926026720735135399 1072914011213846795 1921439973677807969 3566900245271652788 13086582475457187516 976399180457393934 12173437193108133920 8299941363172922516 7606458946487314250 17672678871380354287 13692841911110717018 15800691114220247233 3956993435855077942 1757460196266565690 5224619885787417856 11104720911319084330 7329488535123508752 4622739415414979820 13613379750022920821 2403694874747646485 12532096770863166385 8417895159941506973 8562541945226884707 17998585643576683967 11134383736994496553 5426844436508168899 10608459663120169222 5399453800157202046 170938207861781013 11807896964744929754 633229231628921786 2440935115034199570 3025970841938177612 14220608923810716220 150
next_genome_id: 10100
next_species_id: 122
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29]]
  splits: [[0, 7, 10], [1, 8, 9], [2, 8, 12], [3, 5, 13], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.05139837044103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10511698475514808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0678822596288004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25138373538893655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827153069728941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.617567806579805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09841749627261057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7018426711926589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2657834287979473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6089351883087388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9656287546672955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1569122631136617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25967867258535426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2100090917831308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25138373538893655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827153069728941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.927357509038985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09841749627261057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39776436591314496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.039586957846206694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9960480101132634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6089351883087388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4885797442622382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9574727421467579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8410839659539416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40955093591274816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2315741100577701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827153069728941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9843470049294429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9729736850621489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09841749627261057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7018426711926589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9558541348808182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2657834287979473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5154537001760295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9656287546672955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7580951066977462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14141327679582014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9744245998991724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0325033951020468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2239862716035681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.617567806579805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961014438493865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6697475378822992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09841749627261057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8490035042517171, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9964119113992247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6089351883087388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9656287546672955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6579018365626386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11249390996846953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2239862716035681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8848681765850663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8089844818020382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3364589463292392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1451895416496796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.042700562714975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8298632814663338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21162387017265782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7407874814296849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.05139837044103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8604014439674433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.96533841037302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.532577701942992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2960867963957186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2151092747130442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8638150489977775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7308136174320088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6089351883087388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2822694412592786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6644892820749497, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0154728031439797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.076601353453298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5864680536205633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.852053080525027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0678822596288004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6713118027511931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31014668015635616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3735091352503619, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6882844684672924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1338729627300514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2952972802881775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7800977396051283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0644383131967694, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0154728031439797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.076601353453298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.132735039466258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4984238709972675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21043455772164021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4811098949772323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.172879972588823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8089844818020382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7971567341578673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21162387017265782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5972741104618203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8108496260822058, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6579018365626386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7071945242652455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.532577701942992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4811098949772323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226937152382819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5718173750331809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21843972323280192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2764860545533216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4322186154366354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.012580956608503224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2577766070934362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.576105562815795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4776717040474928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.532577701942992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0382366274003427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0669459540654909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4174890341768738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3842280987335937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9976653517232058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8157884363207946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.012580956608503224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8987848115808137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4876820330546472, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45607052820663796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10511698475514808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25138373538893655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827153069728941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5452922407768321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2151092747130442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0378923579021504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22218897985957808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0658262112505394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2657834287979473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9656287546672955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2577766070934362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1006597044418451, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7580951066977462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3904660898800081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3312268316652787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2239862716035681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8848681765850663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961014438493865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8089844818020382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3364589463292392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1451895416496796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.042700562714975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6173168590929716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21162387017265782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8752036054674668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1523601306074951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.956335413335965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.9666336414675545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2740203691945924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.628713148788854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4811098949772323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9092214140814361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2793671997226858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6882844684672924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3303295576561203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6391672100889156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3989353522017185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2577766070934362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0154728031439797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4489020076898482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.852053080525027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05346576940157873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.532577701942992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4811098949772323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226937152382819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16357236683043186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06631774289992398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26838311825001687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.033009548723876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15167881710973594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4630650126471743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0622995635849677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.283655297390207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0678822596288004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3312268316652787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5934334551104334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5703354636161873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961014438493865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8089844818020382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6882844684672924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.042700562714975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3142520090363505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8681993568592263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.60055653931168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5025529914866321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2577766070934362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.05139837044103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16025939662743272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.131183954176332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5587816199592339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827153069728941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.617567806579805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09841749627261057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7018426711926589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45363990390741715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4658791291513213, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2657834287979473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6089351883087388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9656287546672955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.05139837044103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9738420608056424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10511698475514808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.230555991626397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16016166490095757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25138373538893655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2827153069728941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6617467016802014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883507222622136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09841749627261057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7018426711926589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21828024534599597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4559603821433247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5522762369792578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1491859405318001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7580951066977462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7313736260923914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.655615057212275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.132735039466258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6770442332449729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9064831426195226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.567112706721584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8717928536801112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8781214899395593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04496846099399232, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1451895416496796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3123276791099572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5264334766429766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.012580956608503224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2577766070934362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14137146466714712, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7580951066977462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.132735039466258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3312268316652787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6790538248312995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8848681765850663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961014438493865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8089844818020382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3364589463292392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1451895416496796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.042700562714975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.159890757053727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1826872366487233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0208808107957805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3431967136319135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4366072616946999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8201129199182775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.076601353453298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3502104887463904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.852053080525027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0678822596288004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14722546999476144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4811098949772323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226937152382819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6882844684672924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6749311337334818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3608265910065138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23337673335349265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2577766070934362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0683270276292594, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0154728031439797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16717916734307248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03381860864588715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.852053080525027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.132735039466258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3312268316652787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6523701611194623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4811098949772323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9279269664650114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226937152382819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6882844684672924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6608576057575448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4176482370511785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2120656722513241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22968326298645292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8621157039582397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7749984690941623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3312268316652787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2239862716035681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8848681765850663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961014438493865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2097460917300757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3364589463292392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1451895416496796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27920189905558546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.013903210297381619, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5108881826192262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6173168590929716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23915846076832598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4366072616946999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0154728031439797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.076601353453298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.540565033285932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0678822596288004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2668688941996475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08349860120748359, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.617567806579805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9456128806058273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226937152382819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.417315494938609, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7018426711926589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636452129592196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7724974422551885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2657834287979473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6089351883087388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9656287546672955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0564867401588165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5239827779664823, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6579018365626386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.076601353453298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9432035181869081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.852053080525027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0678822596288004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.532577701942992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.460314134702259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226937152382819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.294893621358827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6830651664000127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19192149945847237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8298632814663338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15167881710973594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8746110188087381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6579018365626386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.725988338081791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.616288099719359, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42322527066884463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8291989581487245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.532577701942992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0382366274003427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0353537797275183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0669459540654909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5152240137505573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23055366894712032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.397249264767505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9015635830186475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.278835350817189, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22981311056544484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.012580956608503224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1107891253951494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3827776962138227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6194159393651739, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2515500393522736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.866405376541933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2104860218177307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.556326616304154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.127996811240255, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 5.753541180870212, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2515500393522736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5455831749362603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12954853326684423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7672442603119864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.418580030840145, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.0033673990379475, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.236525157354625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939074237684801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9202302141080396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9773579475659233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4963906740159157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2515500393522736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8673099863415132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.556326616304154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1978125541130686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.437771870341859, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 5.753541180870212, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.879302360619141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.350983443883225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -1.784949102775487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9015566123762935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3419015893961093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.301654426740227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0952214396912496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6666840303811978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2732893632096377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1991774258237291, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.796318807085996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5535185974383938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5455831749362603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.377374618599124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6346758623686062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7192510903828777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.036596294289368225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09565553651092829, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.182478389750292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.269930739336603, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7382330688283499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5888674615361618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0015335337079057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07312497144275243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10497711830667322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.516939201949321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.642206306122684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9444772648654534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0392306224335808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908852026514182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09565553651092829, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7534628093868565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.24316012692025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5455831749362603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41496726476254475, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9634485209692548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40803433625577434, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3897521901559863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.241644960479388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9793511209963921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.584041898635125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755623684252186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4130241240455559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48211362307334693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8277579409936768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5712242515509932, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8486571494385997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.736497856981514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01222013536979416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4230418623611687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07604604582951023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9737580322354437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5315843868483114, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.13450203837094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5319000240073226, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2515500393522736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6650791026822405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40822784349314123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16261866632400235, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9156734303558689, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4847695404343217, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 4.906849147968046, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3984204112361547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4926163888163368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35726685940681957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.580702483949928, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16591034130154725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9849425179035987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.00864508607908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7126742199003746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6039096224039109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6040014460218587, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2852140851517402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.371294501834273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.00352489990444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4130241240455559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2348809060737922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5299184233770484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09565553651092829, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26838517477403934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.603315629629752, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7701914338036375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8775549692127822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20799923652910812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3159100551234686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9007654328253308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23695631847740894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3213384413028777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.70110038172043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08931080696283766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2200155767695722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8077915045290482, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.556326616304154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.390754703245453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.643004338145039, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.250531048118223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.685208674857539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5715082525741568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5455831749362603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14682626425011414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4130241240455559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0523919058759494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9238206769673046, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9366279427837787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08032046963736905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.797415456091818, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -1.1232147828319385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2903972223852955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48928173564635524, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7915029002241329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.489156408472865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.145092233983632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5275569656223458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.774263539228827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1872944751100567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3827776962138227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.258270765320083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5362506151090174, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6288361436476668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34198307272002126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2797932352427845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1974098073154096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3827776962138227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3331975901558106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.66258800271409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.393718764789239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.504251263864038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4130241240455559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3727227341269782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7411796302524584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6671392450964961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20547137406904348, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4704381086644738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.308317349662242, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2515500393522736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8731458763392492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.556326616304154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3490249948975299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05166922704926047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9512126512039543, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 5.753541180870212, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8882012933760783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.065870830024981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.662577456205893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6154662717812903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.556326616304154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18986816393845618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.137653984873562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8565057358870627, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 5.6922557949969255, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0128373090642544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.835762802075102, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.7487678571300826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1868483386620241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.302567931463896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.046794117130076585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.195652780598746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6647208811658236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.556326616304154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4847695404343217, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 5.753541180870212, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.322262326228718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.380114063512415, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5853210930721466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48114873697625016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6893149433386921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6032704063147127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023555702745816476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0358837232478717, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.559386124081576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.102595241293555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.130755354078389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6415719297747384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5281271960289224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3439270171322728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0520947239780463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4274849850541498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6792163706100957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8342028487773985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6106315159693636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4977988845775443, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22196312163043952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5928424968820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.261221747291207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9123316180053256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0725557530646075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6562720386832357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8627359751690411, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4469698334079527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4030067639293575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7778792564020339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5455831749362603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4130241240455559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7443918631149405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4433347383892914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12493518763914735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09565553651092829, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1538466939050812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6078767054525217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9981582670338576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.173666952918264, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2515500393522736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3640138841968814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6734998708767164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.670409030999452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1168316151525188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7309813716846789, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6482036222206999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.76157066106171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2366534138853753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4847695404343217, enabled: true}
      - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: 5.753541180870212, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15395866101780364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0545955775933504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5867873495999616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2386054324872688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4057647969857904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3827776962138227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.440142692738378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38151633776508065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9931390013392778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.407793523498616, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6010660153400909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7493687481584097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3679932782571345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279407446923478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2106056953024307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12281197273219946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8304030279812107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9572869079531331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8271310269023167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7052911511283444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7832627762456408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9234987245960847, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36765342306023796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9974597982957344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8548245161498598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33120416322625384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32100679801145604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05035771602470912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1528953161060465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.130844051864105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4793672447936429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.551469411904857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14385836644268257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1024557985458947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.027679093695813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10882323119269899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.901142666519541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112173131230502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3226013308491725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635210752394154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4814061034841182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07651930006134522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2363259840561667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8621408600210178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2942295070343013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07676593806262544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6388830056016346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18951829298298684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4112265093369789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7022453557347852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.030619021218128872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5316518870666416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4611479230874339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4173606995468253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.901142666519541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112173131230502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36765342306023796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5690532536795903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.084808488454248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6751523819154442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4808257221650687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0476115763877487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21770002066784666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07676593806262544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2385281420909627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26390548390285457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018137743912940207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2813725062517598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7000538461870243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09367060270009242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7078050640445475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.027679093695813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1550956014102336, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6867860410092088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4562117882780299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0651411402071485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3226013308491725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635210752394154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.78916678707841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6751523819154442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2617145989684628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.289132325629869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5785282079258327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0642823944831798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3568622026417168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393165511232013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1985560663750831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9889622385577765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.094053753053367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.027679093695813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6391423798697984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9983359222477666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.203364870392772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07850647501856789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01685372526472101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.140389667964096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.042939234801550874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2748459788247726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8217246274412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8428571113879058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1511987866150095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21587166668007501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6436657719420905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38818371938429697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.284386606760838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8955274308220922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8165334906954699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.744979752290432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3688527142522803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3991405467169011, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4240066942842652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4173606995468253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4562117882780299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.901142666519541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6170757107263717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112173131230502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283976352282015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635210752394154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.286153129921502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14111446571697916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4808257221650687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6647434204307001, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0945799111697767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6666063725490055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6388830056016346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2973153929700685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4489679526664836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8621078945140659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45052258384829436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6579120290999396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3447174581202184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24958775526495153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9974597982957344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5348566272918664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8548245161498598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33120416322625384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.852297714176499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0162742070345683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5709957044486385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5259496450124435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.976685955675074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393165511232013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3226013308491725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.30918830007234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5207827615853575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.018601954848796565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1317638498946607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6240504289398736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0200670354426364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34495796347545515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4611479230874339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8055502205181775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16876783445641347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3226013308491725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0900939221676236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4814061034841182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19120054216938687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4788216017772924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.214355097183915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07676593806262544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6388830056016346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2973153929700685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8681789770513165, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4173606995468253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6395684513177634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6170757107263717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018137743912940207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6751523819154442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.489411450470409, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07888571703778902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6388830056016346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.027679093695813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.019404293765846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.273092954707619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0876744499379256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09129224775680544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.983524607690264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2847598360569843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.027679093695813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4562117882780299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36765342306023796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9586622454274959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1913123326986503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6751523819154442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3011304956370632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4609809813499037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21529457747900121, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07676593806262544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2649230903464652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2383268339513769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36765342306023796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3010310547155801, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6635766400224679, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4981517080796527, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7637935379610108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9839924105158613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0660704415490394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33120416322625384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0466150286895308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.965192004554907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6170757107263717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5949016548212085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02763411885517003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.297064788214615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5881431415951855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8428571113879058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2973153929700685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4562117882780299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6170757107263717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8395182631814648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7661916772642983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.883883210068073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18556487247967368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9479491979608976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.324808258972624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.337712995298717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07676593806262544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2973153929700685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1586617910893078, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13377458464283243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36765342306023796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2456950516394654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.341371766610632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43752220762658456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28689380245453067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33120416322625384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36871489693490184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018137743912940207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6705725197746237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5987257434888331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5148294316987644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.042868333405312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3457096162053484, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.07528875363303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5391387081058099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.335089210243534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393165511232013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3226013308491725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1143280110975078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4937337971104676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4981982261542433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.320387962173864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4611479230874339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0108821583063288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9363491934611882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018137743912940207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37654684218458084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9090980129076804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8368339610193684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393165511232013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3226013308491725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4665938093246422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2660342248103043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.268766574759598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.374121511349578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1707558406120946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4611479230874339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7983270487590902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5382283736203908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8734780744794708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0768855757015614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9974597982957344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.221176692768796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8548245161498598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6592344276418862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5307077325585405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3662286841215554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45805827132549176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2517667869813107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9974597982957344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7243196129618075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20883756944536785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3818561144376917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33120416322625384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8560052535909253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018137743912940207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3506713698104662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0009758020503905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4611479230874339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145231613966121, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4173606995468253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38787756892907044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.901142666519541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338415421198521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112173131230502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14534424554702752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6009598442256419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4814061034841182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6751523819154442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4808257221650687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8428571113879058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17388182104352798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6388830056016346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2973153929700685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.58351954150087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.050315059444804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.901142666519541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42964575698408797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112173131230502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0727704124735804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48703071961378164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8720532415607885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0306548615635973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9037992691360124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6084914630608576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2581463516932359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2973153929700685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2086330419499272, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.006667330485274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3364330011890845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3711374432987304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36765342306023796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9110277063781452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5635734317724304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8111258713251241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840106628108964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1659723158008513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0883864584818361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.421465966056747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.145526455009034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.308147256919508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07705652548280273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33120416322625384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2316000399880054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6170757107263717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112173131230502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6697732359279701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635210752394154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3597274478854223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1337939181929158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4808257221650687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8333878265188338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23347066656242488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8428571113879058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33736325179656496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6388830056016346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12843387270990403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6302277868639012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9646563678221571, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2213434470608866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22088884794309932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8921815289873085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7611763753016664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2436281487724303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.122471499588035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6082743558907315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5107421532723464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3933154866531378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1670505951760703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2565259744061072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533368333074683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7225719651285756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22748028137044207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10061922788876676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1913720873204792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6579028606937538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8092044563135878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5107421532723464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3361730898212048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.802825333191028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9560396020520663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01853288278120746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0462798811556413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.643287225562173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9369535157213958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.476166280326899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5107421532723464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2392143522130054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8470880019678702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7705745315051893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49836695480747856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4585680846387219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2858197314072632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6534782307223593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40449575681286537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6840991352559362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.124395029945366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39899316511022925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.268147144310711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7010869530706552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.058125389197950295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5791018019912144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9787366375087907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7943997538818295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.66728534267942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7371976215425606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7845509074192598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11213577137966702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7043657751083447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2970442688294825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15221944295259748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8995211834437262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5107421532723464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8290118345308504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7345993125424926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9747176280116528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3281510799694499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.01260582719275, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.375017894794185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9374761199781954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5107421532723464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.873637165570821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7141731698017788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008993859959012404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.109179057968351, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.20216344327847, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4510958644946546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0394967517288243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2512449731485975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31461411121955796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.02734695035844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27431769143534546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0908578654740757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
species:
  - id: 78
    best_fitness: 10
    last_improved: 88
    created: 65
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.28971409197694004, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.23564348700243, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.719161030296017, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.248045283280461, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6909163653124454, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4464271734734988, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5128494659258668, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.4142170104908405, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9706158562079517, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6420379880593994, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.135477064716024, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.30875035869954487, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.227457811049617, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.49140396282880583, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0553562402914893, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5986394517668848, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7310695501231914, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3397003591786811, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.729347600159094, enabled: true}
  - id: 100
    best_fitness: 10
    last_improved: 83
    created: 82
    members: [10089, 10090, 10091, 10092, 10093, 10094, 10097, 10098, 10099]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3447643145163615, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.306412799509018, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.28172079329277433, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.710016677384663, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5795346196167233, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4953752985610262, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.900917212451538, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4535591861064376, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9779515762978276, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.346629136797505, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3507030232490922, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4541460259213682, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4261294454177, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.37494091331275714, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.305511194970177, enabled: true}
  - id: 105
    best_fitness: 10
    last_improved: 97
    created: 86
    members: [10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 13, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.526230292036375, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5905450174617572, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: false}
        - {innovation: 4, source: 4, target: 5, weight: -1.678008259851694, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.6225551184169236, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.529564212274227, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8948375930459596, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.9360729228684064, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3916011676191677, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2287178316960512, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3827776962138227, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7154316396821234, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8305861992200045, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.40996765907879573, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9244165433886847, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4847695404343217, enabled: true}
        - {innovation: 28, source: 3, target: 13, weight: 1, enabled: true}
        - {innovation: 29, source: 13, target: 5, weight: 5.753541180870212, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 99
    created: 91
    members: [10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.189241523525151, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8166075018141443, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.07890037616282636, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6170757107263717, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8585559681305824, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5891930073187891, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7338060428445645, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5938594354887292, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0748340972370132, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6751523819154442, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7488432804491545, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4663607441903515, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.742279854209415, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.001111994775127, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.09883493995670561, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07676593806262544, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.835971050663945, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6425913913763371, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.027679093695813, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2084774926906177, enabled: true}
  - id: 120
    best_fitness: 1.2536125868798051
    last_improved: 99
    created: 99
    members: [10095, 10096]
    representative:
      id: 9994
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.283774900662989, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9319695398047709, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.451394967885864, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6538791803772748, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.743296154010697, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9212780432170782, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9861727870953174, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5107421532723464, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0215475508510303, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4054601954068158, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5041570058351501, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.05339820486186042, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5894431611462667, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4957769974479448, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6927138929910552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4053154748444414, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.146596952932933, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7230852431260297, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7047474810825793, enabled: true}
  - id: 121
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10035]
    representative:
      id: 10035
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3897521901559863, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4308184565583322, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1476213653966825, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.488735143591249, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.47284830401871, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.241644960479388, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9793511209963921, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9593527307363712, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.584041898635125, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7755623684252186, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1546813815157667, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4130241240455559, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6631496474041165, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.115894639214558, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.48211362307334693, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8277579409936768, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5550454782551273, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8399999422979719, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4148054491210474, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5712242515509932, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 307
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6415661419170713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18369658035484693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7012704835167165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6531988727921345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5410272407390762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3293187512439961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.031924512807103705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16668976763396204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06623638488697514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.639010673876566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19909331495913674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22397422332862296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9992064898795119, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2639145420200546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2925409125870306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01880047848225181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1627074546863685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31418339431369585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7206768419667755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5507652797749156, enabled: true}
history:
  - [0, 0.5607016335209278, 0.005669255096906408, 0.055786275590542944, 0, 34, 2, 6, 20, 0]
  - [1, 1.9865791598636642, 0.06195352002300856, 0.29923003859326647, 0, 130, 4, 6, 20, 0]
  - [2, 5.48427169524221, 0.11730993479061137, 0.6395675641898984, 0, 260, 4, 6, 20, 0]
  - [3, 10, 0.4968163531314632, 1.8717576388289532, 0, 307, 5, 6, 20.01, 0.01]
  - [4, 10, 0.653072829541315, 2.05866090368778, 0, 400, 6, 6, 19.96, 0.01]
  - [5, 10, 2.1598048534949665, 2.896461065762216, 0, 500, 2, 6, 20, 0]
  - [6, 10, 1.3909665468117784, 2.3789667267800483, 0, 600, 3, 6, 20, 0]
  - [7, 10, 2.1588154910838644, 2.977756407813278, 0, 734, 5, 6, 20, 0]
  - [8, 10, 2.6911462868976592, 3.3944022209232223, 0, 800, 3, 6, 20, 0]
  - [9, 10, 1.6648175398783538, 2.4211395074153486, 0, 900, 2, 6, 20, 0]
  - [10, 10, 1.9586344307478623, 2.781583718872622, 0, 1000, 2, 6, 20.01, 0.01]
  - [11, 10, 1.7784241669417669, 2.5010748137789043, 0, 1100, 3, 6, 20.1, 0.07]
  - [12, 10, 1.6100412701897633, 2.462659517998284, 0, 1200, 3, 6, 20.02, 0.05]
  - [13, 10, 1.3091838763762056, 2.1739284357063218, 0, 1300, 7, 6, 20.14, 0.07]
  - [14, 10, 1.346133364084466, 2.2827100946012813, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 1.705154875198606, 2.6472137483638125, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 2.4140777921983885, 2.950935792451759, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.8185004379768293, 2.7339771316386963, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 1.6445662227871032, 2.422499325768853, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 2.1559510105569903, 2.984888696213582, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 2.1877599451127248, 3.2459636103592846, 0, 2000, 8, 6, 20, 0]
  - [21, 10, 2.2045961242137437, 3.0835602882735675, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 1.5428094543099482, 2.8248198479953794, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 2.3031583846995693, 3.1555873168682353, 0, 2300, 7, 6, 20.01, 0.01]
  - [24, 10, 2.2454412110274564, 3.213644131419901, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.9255949427548, 2.904407943187445, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.9355754323375274, 2.898431976590939, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 1.7288721703616279, 2.811551631155216, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.5746741997185936, 2.7016459588460386, 0, 2800, 11, 6, 20, 0]
  - [29, 10, 1.8933164205036366, 2.78379870680918, 0, 2922, 8, 6, 20, 0]
  - [30, 10, 2.107524539136256, 2.771950736418866, 0, 3000, 9, 6, 20, 0]
  - [31, 10, 2.503745274106938, 3.06851084289864, 0, 3119, 9, 6, 20, 0]
  - [32, 10, 1.9421625088162822, 2.8907791270824896, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.2050048471341617, 2.9562205878002974, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 2.0367163649841618, 2.927196558893462, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 2.3131139592828345, 3.1795428619716963, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 2.322073780180253, 3.2454660299980342, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 2.146066437269308, 3.1355642188796513, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 2.1972817194752743, 3.066196404494272, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 2.44571286401519, 3.359879005093504, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.6088691815119107, 3.224638955382079, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 2.773238391463386, 3.4430827231571963, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 2.681031895886033, 3.207028469812989, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 2.218449554182087, 3.0639209690778735, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 2.720948845412039, 3.337635952468368, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.6337278470960235, 3.2250941281159595, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 2.24681849628011, 3.128398602772295, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.7481811112947354, 3.387268991826869, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 2.11455721987475, 3.1424290810962963, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.4697108205802154, 3.0509371613486573, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 2.134866267589951, 2.751873700194676, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 1.957817089021176, 2.8267251188148506, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.828506834697019, 2.851444412739814, 0, 5200, 5, 6, 20, 0]
  - [53, 10, 2.292557119234192, 2.7810295895001382, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.7996683204415942, 2.573083906320507, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 2.367312463693792, 2.9239388175121386, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.8962875652970053, 2.9356961638574988, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 2.3462348397086, 2.9468291915492344, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 2.7533889690578217, 3.4023109809302894, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 2.1903236618736592, 2.7883930621245776, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.2556015169747194, 3.0650505418686094, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 2.406246186023648, 3.1739499882379976, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 1.9197339629672918, 2.6815456260184045, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 2.2047691065294357, 2.735516700583741, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.0994180531832516, 2.8419848774597907, 0, 6400, 10, 6, 20, 0]
  - [65, 10, 2.4336028631913544, 2.9222303596491326, 0, 6500, 11, 6, 20, 0]
  - [66, 10, 2.5759096945728794, 3.391070276322015, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 2.3229380933152046, 3.1279048613383797, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.358957786682986, 3.0522033598362506, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 2.6449170052516564, 3.1971382212544155, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 2.6422005872909904, 3.120985175772937, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 3.315797997658883, 3.6478290748024107, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 3.1801944442033534, 3.5641331189332153, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 2.1056575188885756, 2.9671706603451202, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.1336494728469333, 3.0791275015299377, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 2.4157851938062285, 3.1598415037775918, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.7383077289015776, 2.6298510027691804, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 2.1615565243016213, 2.847737140014187, 0, 7700, 5, 6, 20, 0]
  - [78, 10, 2.0768551218326348, 2.7770378149731165, 0, 7800, 6, 6, 20, 0]
  - [79, 10, 2.680969768242635, 3.3518707608745064, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.748612571338544, 3.1897441045156025, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.2899976139652947, 3.3344615255536145, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 2.025243415838587, 2.901383350927881, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 2.091540923488042, 3.0313011545825965, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.429957400909598, 3.098865268405364, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 2.2144496233898363, 3.0694963921939618, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 2.326221456487708, 3.255008707101523, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 1.7623834380921295, 2.6965263882358097, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.167370950404151, 3.0062460679839558, 0, 8832, 6, 6, 20, 0]
  - [89, 10, 1.6683358324278421, 2.664823218731014, 0, 8929, 6, 6, 20, 0]
  - [90, 10, 2.1868581421830595, 2.9323993092132983, 0, 9020, 8, 6, 20, 0]
  - [91, 10, 2.5752915761486563, 3.042395589108924, 0, 9112, 7, 6, 20, 0]
  - [92, 10, 2.108052362932069, 2.95119426806711, 0, 9208, 7, 6, 20.01, 0.01]
  - [93, 10, 2.045174007541263, 2.9326330830824157, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 2.349368712651406, 3.089117188420643, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 2.3630463939339963, 3.2504030742109244, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.9209524383632068, 2.770942126522453, 0, 9600, 8, 6, 20.01, 0.01]
  - [97, 10, 3.0014161561855404, 3.2752514884774815, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.390136061704371, 3.184219771419569, 0, 9800, 7, 6, 20.01, 0.01]
  - [99, 10, 1.914797749459452, 3.0253888986491897, 0, 9900, 7, 6, 20.01, 0.04]
# checksum b20cddb4a8f56e53
