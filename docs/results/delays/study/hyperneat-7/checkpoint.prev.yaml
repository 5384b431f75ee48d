taugait_checkpoint: 1
generation: 18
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

rng: 143356444075488721 3883238913836984372 10766302825609619098 11038113071793542641 16173801461970029861 8533961326508412186 3670947814018896941 1188674445354090169 1499152736404207092 3140100176199831356 6072667963173361587 7525160237519750835 3724303066379965781 14896945821513833926 4998165747025745678 14119843581853242855 1614399347855075820 9921528462158550380 7153534775661734435 12991024677022632164 14451519693825778725 15857159462293236300 4332610499131292887 14000181948627196456 5841211202268503695 5639364995655333740 172800281058847878 9230432772127890997 11945103754525367047 16589875538181872074 9726267171105198075 1010063716537991154 1121039976038517820 16537439651121636132 17596438461575051892 10562768700820941970 7403974061207861828 2792405178879118934 175087871829212352 16164109614303176445 6620611534915423566 17550326207256535503 9880291899589518332 14096715255478475955 17070776736506956845 14126341670440309043 14740776420906377323 1244438087469992600 10514203258668571226 5835025857636624928 4200147446520705324 17110300828908180709 9613349587787336626 18131189690609286163 12504316600005975437 418914670448662965 12691568209362913268 15387970563566577880 7812962863149940739 3931381863629771767 1958280900978814010 8665109466057357156 10358005101867636015 9731797288965680445 8373156700420812793 2412314672865177725 4621205589171179610 16327472380366615504 4786859886767824284 9493400019559709856 14970610714239600987 14045648288607567234 6678737906112130060 9950531701315989353 748275780245867108 14602418194675287469 5744997585045285697 3341216652265709019 2780140145179490494 14161611533635095871 3221626901617317699 13394308098126079769 3244569642086945475 17754302801439478904 5755494220886168452 11880558221565244939 11811123169883643413 12143391655632260593 17128552648691491782 16916759174742065540 5145974362703197338 9538958802828556561 8000790471579805247 8295926418695789152 15370313161442051822 16046803847648601113 5635466832990586151 3733786588854505561 3299105162220554505 7667635035055892217 15932759826336465138 7438902908648374730 6220169940932165824 621961487705507861 5740375815322199585 2522916790809280031 17729417830745367889 11513118005429730939 9973421695740631186 17030330119976641276 6961973090559985055 8029520862914596188 6277212355665548839 196317295922677635 8079775448241919756 9772857082694377031 3438337475048640158 12829474144991676022 9702828219242928151 10314098302531162393 18117781037140495253 6746377589691168235 3064097402138618867 4941511243708497747 13078001906927677025 15963271588202603845 10074119684336781571 993062551313041488 17937294742180613155 6021530526834533374 2657248431289816188 10189925423601420742 12283600826001065782 13393882095122807860 9557977659686060224 12126627123411075523 15079947679651291042 2331592331635872711 9118574375131769686 10568661446041577204 10550690115510166536 891031801437126897 12876844847190412918 16991210875359591748 2063197625032468365 2916415556260064928 2308281501986935886 3011095942296164767 17486089139290111735 1027300261092634439 3247538836391882167 12425684537058997284 10412428739365837158 4761884573556789951 5312112235403886610 379847241692788596 13184194957929917598 9008800741290615889 1103197190548645727 18069559372868875807 3405958946646707664 12985964240144338342 10859286930959924431 292380158640838986 9897999551996316402 3313937382350228826 3612940430471952188 549028967877929909 14662614186555545265 6240249602342363708 5077414165137557886 11450302906646476198 2818644325995496491 14609398531358521406 13472579304471243519 6267549032994707103 13452296992278930 12964283716665341659 1237908258774805045 5666545775400030685 3477327647618684056 4373391987668198807 15303332614909628300 3481207161997146269 169993258980124960 12318668113496259810 8863806332299759962 7064037887746076339 6009546916675124218 14407464929205144899 6743401912554706617 1446659458294070122 3051952199524805933 12624914837044823094 3928813287199535372 5807310566767849359 14684818343259673490 12054604112954750504 14238046456971418902 6800661120915600794 16448123995864328216 2183085908425430135 9025219477203255357 4042435023306355642 15282512664611725645 736871787539112059 9937003115949362026 15005152761282406716 2490145665276518287 10466934325777395949 1142152623833081751 14578358051920223268 7285062367378636162 16467049625854215618 5558184556357258558 11178920873121584532 16919764351249592765 14956449426826784946 1209040358063953813 3018937642751916088 16134249501873164124 5715495821126602801 12469781001559662630 14257126728475372184 921241313173398108 331893623559192801 8586928883562932387 14154097647670573147 9219155425690141799 10198349518889424328 10136053917052012569 11815440192726955299 2125106170680790847 9676796517515158667 15364408250190135661 1986317419488078020 17289520919567282898 2930540754387792665 7548697046979790441 3187946099182515198 7805865047467157580 16680984980218142948 9856244635226841464 14719192006149621896 1668950620267383883 11291171976260508070 15112048901943304350 4439506972832878567 6549193581068692627 12380015828345602198 18400487449686293161 6681399626420118353 10508268710683171762 10148119404062616557 8172292821022525730 15401498285067579263 15760426140999326279 18221150697475057657 17201633874195307145 17005216740799596441 13021527883350515082 4727731143075360366 11871899790606749500 4853493381018505993 17776138570008506487 4541414646852296901 9506633455654282400 2364283388740934972 16391399119394252498 15960693938739104109 8561991041551987920 7851156455657786799 5369128809745201898 10745625254090122285 6634637161644802242 7546953609773125921 8413613937772257097 11627645079595344070 15484346907233219082 7403945157437131617 11057242171664659199 3605362412524189950 7230318143391903975 13063947158113696227 6339934658478669830 11360284910519970165 1553578718877692806 3695181521675164 16383818698122153815 2176840742212149014 9791779977346718643 16670005951683036251 8983322087055201946 7107874414554856608 8752750865102237732 10847849638809766672 12965687475960225988 10290016236557868882 16532480956938856109 9693386206088868371 17637387587025782139 14410013353760608080 16607853787556793916 2570076293099211750 10432943346490621662 391353927896672447 13870611837001192277 11077667148706031372 17679105403434917649 8407415490949753936 9287254971551080433 12002834953916404853 306
next_genome_id: 1900
next_species_id: 3
threshold: 6
innovations:
  next_node: 8
  next_innovation: 12
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 6, 11]]
  splits: [[1, 6, 7]]
genomes:
  - id: 1800
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1801
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6756622027462944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7178844000868527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1753009619194944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01946610304560914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6989265857895053, enabled: true}
  - id: 1802
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1041175002715613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7956300322613096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8033486740713252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7510006082969672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23678330848101803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09735221342025308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1803
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28153828122410723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1804
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6804631278276647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3591858481166237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15321346781432377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.515422086765555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1805
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21572361437396936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5214537098348363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1806
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718023639993866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5668113532439412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0897990859322986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1807
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8772748087596143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3082677640226248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13787932098123856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.276799650629505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0878696788550428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1808
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.097682183451247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6310455694913127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6538168452962951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.12061119833797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1809
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.275313797127163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9830794769651279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9158893482043342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1810
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49002254741727735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7881399718943158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1811
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0786104807598726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6193407784449487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8549595265683887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.362132704865647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1812
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2735984826194855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.108453615066266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13684109556724744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9163927008171956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8911595468007106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.571436511865877, enabled: true}
  - id: 1813
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7801854697044066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06656112743224041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42215137437173156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1814
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9722272841106463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34147941799450254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4305272692347952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1815
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3138857035393245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6333523829577317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39217164713044883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.011077373804621225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1816
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0266275325885, enabled: true}
  - id: 1817
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6422353464551898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45236412054859887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43989392842367175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6712948748442669, enabled: true}
  - id: 1818
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36611927069308087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4136702311411602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3084222128791585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5100706949787646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4827515094448498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1819
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8236292994195364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06540863800648977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0284930362033341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34583689563579056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1820
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235964006666182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9684343173425998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2602201732793151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5520732500845547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35168722397226954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20361159286153974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1821
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5288068550258125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36611927069308087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3311783001082516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5100706949787646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0012977071983448218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31954043407340355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26645200233702404, enabled: true}
  - id: 1822
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33291612682216154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235964006666182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0184735247707735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1823
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.55751502255609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1824
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.454549330083926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44094248746868125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1825
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.383424340914133, enabled: true}
  - id: 1826
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7837505347312014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8096814064333493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6422353464551898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6296048596727262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1827
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04066489873532711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6759783022656569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6422353464551898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30852325342757836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17468492530599472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1828
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8836053709348315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39217164713044883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1829
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36611927069308087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4934866596367466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39088520668070514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4026889372633553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37660301963200477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4821085152504971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0486959091044528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1830
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154121152160969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9851905395510265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012408152428154531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4273908060426053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.015778030571401813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19760862575346827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1831
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.686654786999479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.977650894440992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3441366684758078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8984675167393991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6399131381728334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1832
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36611927069308087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4136702311411602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6964275751373521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4241982460605351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5100706949787646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0017024033787750859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.143765152900818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1843993172464332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1833
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5682805758977696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319802965207874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3126236443594813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1834
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1043750558102543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8912777107561924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32070565704407006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1835
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6531323170840284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0554564252360823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75210360693241, enabled: true}
  - id: 1836
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6017691037522898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.686654786999479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9286851534115157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9807529071413477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1837
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03404173570698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30263366884980886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9412549353803185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2615089941087043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43479372434190255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42215137437173156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1838
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3993285092843393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36611927069308087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320688721466788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9635412437568412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17468492530599472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1839
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5620778972897613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7221606451076807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0878696788550428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1840
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36611927069308087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8644873757717357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3311783001082516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14737737996878542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17468492530599472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1841
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3774257747147226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235964006666182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293064979537588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.479737670795008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3888926597188924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35168722397226954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2515627142686251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3318574350190766, enabled: true}
  - id: 1842
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5203454615465379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1695561869701862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17468492530599472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3103435962665079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4054399408420015, enabled: true}
  - id: 1843
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1844
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.693844523099112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0157787713796886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18456344857374285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0241769863824666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3343956356215443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43989392842367175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1845
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4764667396822768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4136702311411602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3311783001082516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.574401690030636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1846
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39217164713044883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1847
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3906047103049572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.479737670795008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35168722397226954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0664902210199652, enabled: true}
  - id: 1848
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8827019575146022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40774530140790155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5203454615465379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1228282536397431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1849
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1222904031166734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1527918875177654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.029985640385852, enabled: true}
  - id: 1850
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7956300322613096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7510006082969672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6750186498428176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3801383595112286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1851
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7033702878617982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.733453674055383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9925027266215889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.506574704099604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9347500603170449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0008164937845596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1852
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.16609047717698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5606135858999464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1853
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14851667602298715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4527959338054832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3731647753200087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.479737670795008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35168722397226954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31998335884648266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1854
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5985500453197863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7146703035278906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9732926743717324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08223958184046637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15230630152090818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1855
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154121152160969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7141870043112223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4136702311411602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3311783001082516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2574488071717401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5285066709251653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1204291620232025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1856
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4956250146236774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9149287038073488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9175739729449977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39217164713044883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6770372189035101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1857
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7170575345480126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.16609047717698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6179666043760077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1858
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5654547615559171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5884111757298911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6732667885630943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1859
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.823552772865668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0008164937845596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1860
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49014878639707393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.679494082033665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6422353464551898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1861
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8236292994195364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4350377543839112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.340594802819575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3741386448673057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0680411695330745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1423849283243446, enabled: true}
  - id: 1862
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5237884853633066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.478937850392475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4618495236710771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6178072771407077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1863
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33837859806717624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2196059582388112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28956658660107015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1864
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7532840806836977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7479909198707877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809406029204442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9347500603170449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.362132704865647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6989265857895053, enabled: true}
  - id: 1865
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.686654786999479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8296180299744496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36157469724622515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1866
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8827019575146022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3817123809539815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2649442042794545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.041298459919671626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0704468734414352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04786087898812991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6580040170370531, enabled: true}
  - id: 1867
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3815670535334648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235964006666182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.818774789280411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.025961924488356936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35168722397226954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.010781045454616112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8755328239316192, enabled: true}
  - id: 1868
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2735984826194855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2399290018683455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6835660534365037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273304921346764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3343956356215443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9394521006499443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6979934660442462, enabled: true}
  - id: 1869
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.686654786999479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.16609047717698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.542853406496688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2503104319869826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11263239100216538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4377907359196904, enabled: true}
  - id: 1870
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2872399471280884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3255697713059817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1880651669629376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734351032224217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39217164713044883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4389359360449848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1871
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5654547615559171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1270995304769036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9866925605891821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.041298459919671626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0704468734414352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5069751703838759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1799832642434955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5542139444150795, enabled: true}
  - id: 1872
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0897046408177617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.015548303471680569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1873
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8236292994195364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4350377543839112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9866925605891821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36327189343987515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0284930362033341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5069751703838759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08160709305660285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.443918538619747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1874
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7757549146651167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.686654786999479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.16609047717698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1875
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48472826347076725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4136702311411602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29253871818725696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08291701661353978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17468492530599472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1876
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.666181670356422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995070048506114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2158731287179037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5113567599394212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16870310054387228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0904655986997915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1877
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4581204491568167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22872796202392623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9702037157992354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8096576056647864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1878
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6007768567535168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.901097362666754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1879
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154121152160969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30263366884980886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.662928648201318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.025961924488356936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03211804892224568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5532860147687728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1880
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8933771340655061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9744521696211628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32070565704407006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1881
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8214088896728908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1882
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9866925605891821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5069751703838759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14911241206684617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06806802439805495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1883
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09952217364833071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7856375343596629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1884
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7902115638925902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9861380855477837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0704468734414352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6506754531206376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5699917869989912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2389824761286543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1885
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.221894049443609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.16609047717698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4748478008609611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21141828878708355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7206392014166445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1886
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1041175002715613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11052801311495164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6294611199646436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13624378435598905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35687150347047114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.337945816346106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.366441408205365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9030503676338912, enabled: true}
  - id: 1887
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45467340736920603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2735984826194855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4789010892018621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3343956356215443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9402019126723766, enabled: true}
  - id: 1888
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5921304015069371, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8468487134917715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27195251551806604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4735581703226743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15605845725981055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1889
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8236292994195364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.701406265524482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9866925605891821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06540863800648977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7024401233471196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.014011241108288872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3741386448673057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4259185786114785, enabled: true}
  - id: 1890
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19629817071685127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3755136721926964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9683138680779733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1891
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6756622027462944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0030227620320669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9757223920226668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9347500603170449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8960566925464111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9087159164808611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8377665933475498, enabled: true}
  - id: 1892
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8636944766299846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7509913734425427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.542536219411098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.029985640385852, enabled: true}
  - id: 1893
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0966347679635335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5654547615559171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1270995304769036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7510006082969672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10421464199754273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0704468734414352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09027508014258401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17064013088798555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3406745985279065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.88717188367751, enabled: true}
  - id: 1894
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8827019575146022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7444832532506056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2649442042794545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5203454615465379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2687577825139648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09520960941563017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1895
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4943206133699218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3343956356215443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43989392842367175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.407314841049793, enabled: true}
  - id: 1896
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1041175002715613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6070090896311222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6294611199646436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3311783001082516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5100706949787646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1646728658003997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4620334258791683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1897
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8827019575146022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3817123809539815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2649442042794545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14302384280648484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08447620954087048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23880438698951062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17468492530599472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7899864673672412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.164669898733806, enabled: true}
  - id: 1898
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5654547615559171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7515301981182174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.041298459919671626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1899
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0299080745277724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30263366884980886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.479737670795008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6346156897498954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35168722397226954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
species:
  - id: 0
    best_fitness: 0.27145863207889986
    last_improved: 6
    created: 0
    members: [1800, 1801, 1802, 1803, 1804, 1805, 1806, 1807, 1808, 1809, 1810, 1811, 1812, 1813, 1814, 1815, 1816, 1817, 1818, 1819, 1820, 1821, 1822, 1823, 1824, 1825, 1826, 1827, 1828, 1829, 1830, 1831, 1832, 1833, 1834, 1835, 1836, 1837, 1838, 1839, 1840, 1841, 1842, 1843, 1844, 1845, 1846, 1847, 1848, 1849, 1850, 1851, 1852, 1853, 1854, 1855, 1856, 1857, 1858, 1859, 1860, 1861, 1862, 1863, 1864, 1865, 1866, 1867, 1868, 1869, 1870, 1871, 1872, 1873, 1874, 1875, 1876, 1877, 1878, 1879, 1880, 1881, 1882, 1883, 1884, 1885, 1886, 1887, 1888, 1889, 1890, 1891, 1892, 1893, 1894, 1895, 1896, 1897, 1898, 1899]
    representative:
      id: 1726
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4500084311850872, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.202743947995558, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3869201890973257, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.14963097150106178, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4628737768888788, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9760697464959376, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.919058669488956, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.134183291102641, enabled: true}
champion:
  fitness: 0.27145863207889986
  generation: 6
  genome:
    id: 647
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
history:
  - [0, 1.8353762253647846e-195, 1.8353762253647846e-197, 0, 0, 52, 1, 6, 10, 0]
  - [1, 0.10781187490482218, 0.0010781187490482218, 0.010727146110120867, 0, 112, 1, 6, 10, 0]
  - [2, 0.11226952566826745, 0.0022008140057308964, 0.01540892226454807, 0, 215, 1, 6, 10, 0]
  - [3, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 300, 1, 6, 10, 0]
  - [4, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 400, 1, 6, 10, 0]
  - [5, 0.11226952566826745, 0.0011227048111351588, 0.01117067580113043, 0, 500, 1, 6, 10, 0]
  - [6, 0.27145863207889986, 0.003837281577471673, 0.02912417592541369, 0, 647, 1, 6, 10, 0]
  - [7, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 700, 1, 6, 10, 0]
  - [8, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 800, 2, 6, 10, 0]
  - [9, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 900, 1, 6, 10, 0]
  - [10, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1000, 1, 6, 10, 0]
  - [11, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1100, 2, 6, 10, 0]
  - [12, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1200, 1, 6, 10, 0]
  - [13, 0.27145863207889986, 0.0027145863208038945, 0.027009792861263916, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1400, 1, 6, 10, 0]
  - [15, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1500, 1, 6, 10, 0]
  - [16, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1600, 1, 6, 10, 0]
  - [17, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1700, 1, 6, 10, 0]
# checksum fnv1a64 93ab89f023a988ce
