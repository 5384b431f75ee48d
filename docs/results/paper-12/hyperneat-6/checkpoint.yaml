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

rng: 17599972525385796420 6593900080414240890 17556422805796998458 12828675245749356403 15821146367247269840 3922945548553448181 15862160432092037754 16710078860172687843 1869778006416801284 15570444511140479173 11545031585315389771 4472892894216279229 12612232424730628525 15506753516516149371 10229451855514942675 4682013534053667491 17003520614715420544 1385127187448963726 2118060295219528437 13696445586542830907 14124371443635182870 13223771532413973104 7891733859010544550 7224733503283916564 2038255105213483820 9388298413378471254 6970841441828126115 13293613934942125021 8427804435751293049 15559465408625593389 3643993652958353405 8128970822566798247 17424094582292448210 12565500886032550313 17293154721467235680 14877751258654814492 3601686066565314243 5493912764196877399 7105956360088439582 3071860459323241006 9791678080703068173 7872324838978047291 3682626976402115782 14529978130355412143 13134592982592024516 2001283139630658455 14156167572588617212 1088358803870233751 15546080038165942391 5733428907969349154 18424563504074142699 7839542784067844735 9453472999979559139 4738795310523063344 122801522175996893 15191687951461659292 4561090452054457897 16647294092224281227 18102989943065478100 9332710635390572316 18380268152908352428 11391329346924945574 15918544286869565087 15149291205594646766 7821353076504688282 4715880164577783285 7767210923608645651 7308948233104269216 3723938715423344271 16534373751293842826 11721008651664674528 13005447051914726934 14717466914301301719 16345164268151031416 6079161445816107898 4066996855444430046 15522311688252721052 1571900165775241195 6897964382478776920 13789220116148350866 12290859317081277150 14861188973772562212 16833309874392413588 14237928939827539191 7168239461659935923 5743832874470098678 5736173884923118008 17101243533068823537 16545202024037156210 1588115603907972044 4188778774869948596 10943397637727675632 7905622718884098829 5303450174791355514 10074944991253081129 15183729045471093997 11270610092794927122 5262905525268739600 4631374773858155575 9789549328393015432 9677015981546318471 16754131694362348967 6074865998524793073 12461686550059890116 1187957101731705675 4247230824580448019 8668615228785915181 16522707036513708127 17261983516455120322 18354707682207480175 2459892452507228508 16014213794732633906 13382601351162485404 3688737411488634802 17942900646390540042 13401491639001651032 16131994090734771148 13911602779950447261 14291050479617419833 3478569817820538036 9159459015124241622 9749212274287128878 8303259245883651580 12174127056302352061 706211035086120177 430374171430517373 11262754763477012947 12455341500668676776 8476530099092868940 17059254769860850064 14573100167870838891 3756157934456751272 364298927217539173 17306794288008409296 2344533567594350905 2197327592785439660 16740928743602372604 12929619038024107913 15407060412570557071 17585718927897317345 367298190694630741 5798062371703920755 15553167832027086274 5362354129601693224 17758892483599315436 16533135793659259805 1921555414955780032 807438698601163472 1239017800809949707 1119815401010799168 13679173573281379126 11885111646022161407 11510666047377813304 14420794090890631964 14987392379861857284 9664451994437131635 14212725732741903378 10980298548562280359 16256650118513861389 6300983692280125817 17285223157019530624 5644832155920018344 11255048830947327785 3229484106194293868 14782098989045360841 2500812756509830925 10289363817552586076 17733646034319584750 15362460670411551666 5792655206739648947 16872563204694782892 574031016239836166 12024068198973448962 10512081041010808284 14626255663530312975 7848349568119238474 2319040187104946433 6625131241373024023 14871288280768482811 12875289193800755644 16270624626841864958 16398198925170477623 15117853425983251267 14986575531881055795 9313917998579874853 149192126078968673 18446046941902390881 13768776647429856595 6608790874615365748 5813235530609109107 14728856900813035136 13233051286996048959 17002074888700149782 2661666232851513038 11081734508952140076 2298529596310376846 5219000614651152917 13152547869300205541 17640747422180658415 13352447134412615273 8097973814624128889 2690390713028992210 3113933403298371567 10272397376794546205 3814058854999344967 9678319464594945912 11146902140417668312 11327310235087558155 3505961976538676145 7815219913939188865 9046601534638556871 14003608930481355129 17705280266465538236 2995274461913530850 3986550843614303195 7848114706618282631 4491795948124757297 1130035700579501723 2584552743245611319 15146273804501917677 11699647573423347070 8506203233102905965 11937781362437676390 12405956009739758502 6811585246772749505 11827168748288132226 16850445009903430029 7756539910477844235 14394368627326323772 10357577417743841098 3598427165836011381 16869710366684377439 10885553783420711966 11644627787560357829 12552244825751181638 12424876281982883862 13873189445508001663 14278215093062657142 2809208679058491981 10357883663253452805 10497787666877766950 9690344961351529450 16558300569097427219 14455393202374855576 1459725692557222634 7594170030258241654 205574657092155027 6315347469980904744 6262654548240180660 11575342336615945842 13612631836655429144 13892136625922500231 4981953808344855279 17329774739109884721 12874313013701282738 12344997485596312301 6385365452270105675 4191814803841949288 5103234271318531524 5896184935187923140 1940211956254175434 10768127369418812103 18057139735714159115 9435125094035583417 18193189834584387264 16027623533852935805 13103681137747689063 15368275091940255461 5701580194832545348 16086055224811662933 17699382683743637380 3417619383017584149 913142844785928607 125968393386713215 17475924775529814602 10303901433724013316 43399421757403538 477126048864582772 7663801017170311836 17514991296196039394 14590309705252790807 12151331733089587333 6115730701295629957 10298618876319317376 1671988656412978476 4434998189585180832 5292172080159079522 6559475055534734169 16264431315716050977 12270697877478877605 7597251441467385802 12883079700974988457 13508864152824648972 10176024281425079545 17078383038580812852 14836179505688568507 8717352263311823492 4052342691065296200 8197357102868174208 2301525183366285540 14677827645409154492 4192485331918386588 2562851397509354460 5903783083598476418 4970564658005551192 10846818742879979540 363003878342532218 9911670402285414261 13331366233347848501 6225832816159886865 16965390255470220034 14625816235667699921 160
next_genome_id: 10100
next_species_id: 28
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 7, 10], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 6, 21]]
  splits: [[0, 6, 10], [2, 5, 8], [2, 6, 9], [3, 6, 12], [4, 5, 7], [4, 6, 11]]
genomes:
  - id: 10000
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
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15146202271719303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2332322356909569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4837986289251774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27459991179785387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5007683743363744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11814893660157005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8385648358818445, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.60599621179741, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.391420267346615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14230746332632127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7304704372043705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02591680605015667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.595791329601736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6488653997818756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911977128320134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48020013054829125, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.14771679442128127, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6824685357011873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9522569157392419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6051813721480013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3035590260959544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1896465174605666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5874013982105513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.842999151099203, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6824685357011873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8274004889391484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7686929594426979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11895686481368051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6167560765267275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1896465174605666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.842999151099203, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6824685357011873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9146798622304799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9751265500543806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241573244578792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.32847056152765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1896465174605666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.657888187725215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.1452265399053903, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3023312029565588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2332322356909569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4837986289251774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2006215043244974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4247328420735762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05953527080635279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 3.3647569684649143, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2493796754229964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2332322356909569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15406552417563754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2006215043244974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.046004549042755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7994802214478733, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6824685357011873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2344758801058795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05622489466192959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17131180224668263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1896465174605666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7994063917561465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.842999151099203, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.391420267346615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8065400529463774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3776218690606008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2204181636079023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8222408497435784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.4636755230295755, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.391420267346615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4432932953318197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3776218690606008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2204181636079023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.460949739164199, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7254617102898558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5720059606422478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327862447430234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3242208762435286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.595791329601736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8370505019827545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8206900022484473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3064131959613192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860301180314323, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.772955142749771, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6564896249149528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38237110509492384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8274205892584556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6689203489328834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4088376512510616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30568706577230903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3064131959613192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.772955142749771, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38237110509492384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8274205892584556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6051813721480013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4088376512510616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5838149005788671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2981696840396701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.309102099658146, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8829691883722683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1670985771727076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15406552417563754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6352506028537612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5231801638093043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.046004549042755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.2685938313403935, enabled: true}
  - id: 10015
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7807341720882408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4325144716657229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1451112293703858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.870455090887907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.247998018559818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.522799081531766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4251168236399496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.372762468318102, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.598799328788268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6925699593746419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327862447430234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3242208762435286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4316073722827705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17525650866555229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5007683743363744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2408237768780386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3425580896758669, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.3377944675701591, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7807341720882408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.223190878969562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7768641500623547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1451112293703858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6689203489328834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17723470189107848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.247998018559818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3064131959613192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4251168236399496, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.372762468318102, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8259546121188394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687648434776483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15406552417563754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7921377055183867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5231801638093043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.046004549042755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.2685938313403935, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9243690009393069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8778296580543314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2204181636079023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4086308868198008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.4636755230295755, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3023312029565588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8586346414882879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4837986289251774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4301167649541907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5231801638093043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4247328420735762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9375681583770832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7303331204804462, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2493796754229964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5169104576216237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18344753198822228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.437094371676094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4014449464796932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.046004549042755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.828389697765288, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137785469424622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7872890144260478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327862447430234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11895686481368051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864310770936044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0014571658491236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7994063917561465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.550814472362679, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.425133299739376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0039356396947372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5868881040010516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9751265500543806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2881184535432557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17525650866555229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5941936467875393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.657888187725215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3425580896758669, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.4632338684890285, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.391420267346615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.047687759103449356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7094415497353039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.428971025873065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.671531790682807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.536602935562791, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.047687759103449356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7496904784664513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4904492064060846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5838149005788671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17478674214989354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.1744129725775485, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3023312029565588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.382185041180801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14065413763610285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2006215043244974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6051813721480013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4661903120133315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.022568395857712087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 3.7219938834540827, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5460549776103663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.713122532812541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.039915165788774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.869581445760246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5007683743363744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16127004598115735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 3.7219938834540827, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3373031548848122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.440614208773742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933542766140912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1774491012942616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9871032723801247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6887801438035258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.0594742750943973, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2493796754229964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1670985771727076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15406552417563754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5753822810684022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9385792648321716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5838149005788671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2981696840396701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.363877851188997, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2815957344045432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.660555266296083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.598729606897903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460115979524358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8442503373315828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27459991179785387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5007683743363744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0653773171476354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8385648358818445, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.6981113296159616, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5417050516703612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11895686481368051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1416149111645484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1896465174605666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4439144411884235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.842999151099203, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.335562978178144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26677573100029517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23651400455316476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.280855516273934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05590699626097073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6259723331712367, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.076525079681786, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7627766234498845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0908885730097142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327862447430234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5231801638093043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3779369671715105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7994063917561465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.842999151099203, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.995502929684354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2680086403808167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15406552417563754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23651400455316476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.53297243053471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1563684100995775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.644528220769747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.015681856418077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.6458376445899088, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2815957344045432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.850952281997476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4837986289251774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2006215043244974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27459991179785387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4247328420735762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05953527080635279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 3.255383696524437, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8570884499360579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.047687759103449356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6051813721480013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40306135443820407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13997156981398196, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.314528411378056, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5974544308434002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327862447430234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11895686481368051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9564261863789654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0014571658491236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7994063917561465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0702527369454127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.828389697765288, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2955647885607228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0657846963407038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8494239496488145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3598142113615692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.280855516273934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550186569029415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3182274848596494, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.076525079681786, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0657846963407038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43587686491262184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23651400455316476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7767356954368987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6588163114834391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3182274848596494, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.504181704602027, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03687025871853064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.660555266296083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.598729606897903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7330662473118401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27459991179785387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8364643325841661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16127004598115735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8385648358818445, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.4632338684890285, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3023312029565588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3086176974541734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26369094659313225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.870455090887907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4247328420735762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05953527080635279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.074471756938853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.372762468318102, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.085290515400528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2332322356909569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2006215043244974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.712827776105672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.392506333078402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33775073726283045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.7994802214478733, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2493796754229964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5092863189417073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15406552417563754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23651400455316476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5231801638093043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.046004549042755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4573405921138348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45598704059532663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7303331204804462, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.391420267346615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.660555266296083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3776218690606008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2204181636079023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2428861902176624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3064131959613192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.4636755230295755, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995630467070689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4374781983375131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3776218690606008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2204181636079023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4500498428185848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.4636755230295755, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4173952090784823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2332322356909569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11895686481368051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2407585513314023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5007683743363744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3651355020940057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6145312561906255, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.532537885866773, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6427587553270837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.660555266296083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.049063170939196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36441477886823725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.595791329601736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4393604842900327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.12298404202648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6029711478952026, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202692058266499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0657846963407038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2781734358489114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15081108644059005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.280855516273934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6588163114834391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1642234676588692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3182274848596494, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.076525079681786, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7807341720882408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36441477886823725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.595791329601736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5614192611260614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.772955142749771, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0576811265219572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5092863189417073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2164486731665187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25969867167160043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.595791329601736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3436700426653573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3953105992983588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6408446704454881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8161326109342955, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 3.5212392001544144, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3495901546003208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.005833073732093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1616373224890104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7685334271001931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2407585513314023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.247998018559818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.522799081531766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860301180314323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.044672273449124444, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0580991976189744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0039356396947372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5868881040010516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.191355107820952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2407585513314023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17525650866555229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5941936467875393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.657888187725215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860301180314323, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.532537885866773, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9647789220266276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5692958123930411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5868881040010516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9751265500543806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36028655015751876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.725111676636229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31295596442894147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.657888187725215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057742323010043214, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 3.1082146818121688, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3555348328770205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0740864410388267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7459975429265787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.16034475887556043, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.362238271328001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.78090446804036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9784306096740467, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.880168892591308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4020063166687917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0523012408022274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.187835754887251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7600480212074538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7686696128083479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.624382879318184, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961570063618752, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6730538221154558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7209974395149992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14046564165556297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4123354526682035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7340430330619494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4686683700210466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9700905236245916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03275683564394316, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10061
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
      - {innovation: 0, source: 0, target: 5, weight: 1.938513869288868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7938488056952913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.560662047584574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.529628470504505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5138902631577462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3047664248548005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2732267347757522, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.901274847198447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8470200727205097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.641675171114952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32489224120787563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.187041098989707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.634733093327237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33248850449272793, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7739423418478926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.675986178027564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4672257339635089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2312469180888767, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0227934022580216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5902818713913061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.732161200612161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2949425352445405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07590792291611088, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.89282638576089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.089830240389761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48370464795588886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7961634854323718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.180874224865996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3565803275757736, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.8241832703297907, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3012222510295848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6489194781878125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3736636067106884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5080058640611382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2031013703081466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8322980601629917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.030239449127532403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4801747553822181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38539053078009816, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19840175063251575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -1.0078546793781422, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.85356170776056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5755012249182032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2681515084438995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -1.4758146082616102, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6762133531714327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8868355142012858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.785521612350871, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4582575004444318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.363485903588318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6098455211857479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.721741421108183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526903862077437, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1957871806671037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6405307305516668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29225738324114675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.24321433970061163, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21850550733632124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2456651930047564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6013335258609802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.037655409914779225, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.808148768376953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.488518270240159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5328394450192426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9862766790164845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6230011545932357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3370528845840539, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7097504260813146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44223721545773675, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5159014010393572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.713656033264339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.025038529352767402, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0248425862248842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6979770391891296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4926830184437996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9350570750652377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6066229154857457, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0387354753213578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.365259176734282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9109238770182859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013113969217902845, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7868031455276452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4426498361339726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9825987542219896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1059131102919766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8757769178115495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9815359648221174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5034878975946335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9261531955490812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.888782085415544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.793744452838875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21422253222177495, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.40443913325041453, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5009326351866713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8155021152753101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -1.295547431717182, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8084068865384694, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10091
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
      - {innovation: 0, source: 0, target: 5, weight: 1.8534685642685973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6309184065159315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0586848002529976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3481330965966938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7983045106570703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4193678565478448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3126304351845133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7173903621214255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8064818009486423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9848565521101729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3273780927019236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601869789201064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.247567389764075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2998348320324318, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.7782805101452663, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.342863877198795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7711528424577878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.491205369955766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5444753470215001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -1.0272688748529064, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5003237933653017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.135019919269822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.312516264154754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018333778765875497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1760068206598782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4447951064985027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4382962298249717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7451594205267793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6190798347196371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1029455179447782, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7440752869643381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.08964489231363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0326284991546675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1871327018789601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1388865360088833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01865081225108911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1108934827706438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6424082819640298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04361991439965274, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10015, 10016, 10017, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9991
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6824685357011873, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.18272722689461, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7686929594426979, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.0076833948584792144, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5000261771646128, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.32847056152765, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1896465174605666, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2970960116788183, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3288143192831332, enabled: false}
        - {innovation: 9, source: 4, target: 6, weight: 2.842999151099203, enabled: true}
  - id: 27
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10014, 10018, 10043]
    representative:
      id: 9912
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0446043614033766, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6758575278676724, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4344661660067903, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.23651400455316476, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5490120670321934, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.757067007338897, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.23197398404995279, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.31252938002786845, enabled: false}
        - {innovation: 9, source: 4, target: 6, weight: 0.15846598828985672, enabled: true}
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
  - [0, 1.6298138154094244, 0.04972050525406314, 0.25258224360529785, 0, 51, 1, 6, 10, 0]
  - [1, 6.479937591655034, 0.21422074299935276, 0.9273262183192306, 0, 156, 1, 6, 10, 0]
  - [2, 6.479937591655034, 0.2727816523411748, 0.8849759766995584, 0, 200, 1, 6, 10, 0]
  - [3, 10, 0.8012135669836455, 1.7004183205888799, 0, 338, 1, 6, 10, 0]
  - [4, 10, 1.3436569485603758, 2.2187024659072425, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.5836862570092627, 2.223199657044801, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.01771503209559, 2.6157254858581656, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.139594348780274, 2.9603526121983483, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.845616741992571, 2.5376966855170395, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.8868233877850298, 2.4795579084473394, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1407414736453307, 2.878215548434328, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.9904957689974476, 3.13232755354058, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 10, 2.2852679686059103, 2.875360115920488, 0, 1200, 2, 6, 10.01, 0.01]
  - [13, 10, 2.452666010175175, 2.5041072917584364, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.5341728062737117, 3.005216018702405, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.1028359456133345, 2.9176343095756962, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.3877814856184423, 3.0480710931347708, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.4013905430752205, 2.70465805120468, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 2.2886186104506523, 2.8249882926175456, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 2.704560764535625, 2.8780704707657594, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 10, 2.51773955188581, 2.7099323428161695, 0, 2000, 2, 6, 10.08, 0.06]
  - [21, 10, 2.1341676695867715, 2.352327256260969, 0, 2100, 1, 6, 10.02, 0.02]
  - [22, 10, 2.2673826625035116, 2.67822153632622, 0, 2200, 2, 6, 10.24, 0.12]
  - [23, 10, 2.252445829746965, 2.5599252979505356, 0, 2300, 2, 6, 10.2, 0.1]
  - [24, 10, 2.1530550389697236, 2.466014265411979, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.0877524473932705, 2.5391225965518296, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.1963701458523452, 2.717102303635147, 0, 2600, 3, 6, 10, 0]
  - [27, 10, 2.566648330070436, 2.776068978155162, 0, 2700, 2, 6, 10, 0]
  - [28, 10, 2.0365177794659135, 2.4129855170096737, 0, 2800, 3, 6, 10, 0]
  - [29, 10, 2.5634538987861375, 2.662759380209799, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 2.576810405520867, 2.616474184681041, 0, 3000, 3, 6, 10, 0]
  - [31, 10, 2.632105367819828, 2.609360719287798, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.63314175046469, 2.6917988559027894, 0, 3200, 3, 6, 10, 0]
  - [33, 10, 2.2926472426321682, 2.4574607550530536, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.8259405283365395, 3.040434282973326, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 2.2514106979662563, 2.571410054740942, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.4608506331236213, 2.950138461473033, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 1.8528134435571377, 2.427581052437213, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.1718572390569677, 2.6859394720952627, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.5243020751909797, 2.9269567010336903, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 2.3756020978676635, 2.477308198489613, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.369727070145848, 2.8363898043156732, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 2.5579851425897466, 2.86327921646816, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 2.521420348774932, 2.8271390851795517, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.4068434997692774, 2.863659452203987, 0, 4400, 4, 6, 10, 0]
  - [45, 10, 1.8425570252318713, 2.2226285805892596, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.6544569443197035, 3.1503551221636856, 0, 4600, 4, 6, 10, 0]
  - [47, 10, 2.753958543438304, 3.216354122169757, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 3.2419139654429863, 3.0672115184349393, 0, 4800, 2, 6, 10, 0]
  - [49, 10, 3.2733689889304514, 3.0661679424357353, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.2116613150305278, 2.44157250014189, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 3.222968314590046, 3.536160670991015, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 3.11091401605396, 3.3509661708666343, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 3.1926660843082435, 3.318992608242093, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.6994541950633755, 2.988860435257994, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.8435033825930405, 3.0554458105259097, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 3.0782229718921936, 3.0448667823926936, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.369306563011078, 2.850786322134929, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.8306631510653606, 2.4321931245719326, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.1644319934884595, 2.719804297590233, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 2.4639559675627387, 2.9800355649619683, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.377362873679993, 2.717230524747337, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 1.8483099429630634, 2.480941186289852, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 2.6109294333350848, 3.0249204817407827, 0, 6300, 1, 6, 10.01, 0.01]
  - [64, 10, 2.0118783435249803, 2.609478038821478, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 2.6788705040202063, 3.0152967612837958, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.3949156257698574, 2.897896805462043, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 2.115752647894744, 2.4545092631228105, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.395321283620307, 2.6880173791331474, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 2.314575642839469, 2.6456007141464006, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.5602093462588806, 2.8925694293792734, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 2.4613286826153065, 2.844727332396875, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.8143972130649906, 2.222084167470045, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 1.7709735318263813, 2.1211177272354425, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 2.171604661448132, 2.5325095962736044, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 2.2802386305205773, 2.5857263140312208, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 2.265706359711263, 2.7795895845209815, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 2.1835281599404026, 2.6918909457390345, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 2.1435061275800495, 2.492442753821785, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.627937440065373, 2.921926668190306, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 2.128704202860166, 2.504039685329967, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 2.767647133232064, 2.983252528125443, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 2.5917459426988305, 2.9816655233918348, 0, 8200, 3, 6, 10, 0]
  - [83, 10, 3.1260922370140105, 3.0970237990987375, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.177194790699241, 2.864537105487279, 0, 8400, 4, 6, 10, 0]
  - [85, 10, 2.73333983627761, 3.0365732464121296, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 2.5552413349109395, 2.5760738984225773, 0, 8600, 3, 6, 10, 0]
  - [87, 10, 2.006208049508855, 2.1617803023763877, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 2.3562752498371315, 2.442244872941183, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 2.8549493505854198, 2.9607097544728966, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 2.5296227695595075, 2.520300812068835, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 10, 2.1363655950754437, 2.6290066913174583, 0, 9100, 1, 6, 10.07, 0.07]
  - [92, 10, 2.4002491615544668, 2.5256413215006135, 0, 9200, 1, 6, 9.97, 0.04]
  - [93, 10, 2.5501360151631705, 2.7694956728866615, 0, 9300, 2, 6, 9.9, 0]
  - [94, 10, 2.1668186334960295, 2.4720658205317196, 0, 9400, 2, 6, 9.82, 0]
  - [95, 10, 2.922723512323383, 2.8244865196258955, 0, 9500, 1, 6, 9.55, 0.01]
  - [96, 10, 2.7185821378452255, 2.642153980036679, 0, 9600, 2, 6, 9.37, 0]
  - [97, 10, 3.104325259704041, 2.978389545747872, 0, 9700, 3, 6, 9.4, 0]
  - [98, 10, 2.588402196235683, 2.8855794927493124, 0, 9800, 2, 6, 9.26, 0]
  - [99, 10, 2.408590742737216, 2.677331097012243, 0, 9900, 3, 6, 9.28, 0]
# checksum fb40e3797bd1b9ac
