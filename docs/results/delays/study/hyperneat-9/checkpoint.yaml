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

rng: 8805198477902288793 12809266138611888737 7031281994441757998 16907304719267776239 17820739793778399271 3817740278349484523 7943668139829024205 473943874621568629 3159072605401525528 5507468491637199820 5828441422908268543 17568361690222643489 2014888351855183996 16508267491874994819 15605559130487402299 1939076987516582802 10406078531585928332 3324640149145463058 2064431775493552815 9283531663427696308 12973920268158419318 5915549992664223132 13152152989693589573 1587535809625527308 1759997198429438498 7497860598054171442 3595274568363174911 15029121122628087324 2598931576076964340 577884628899745900 18036929894369606616 13160205611159242527 7373945618464626661 15533453627729005765 5485417881950116520 16709984472266724095 9721145580198340623 17041132641499040687 17999541242716950715 17830621991473735089 18219976747027480289 16612287155656048005 17197229943332555935 12229133543985645243 9394459194855647255 9934115477314536195 17042049109728484192 1107846749022400448 10428896580837244068 16142605620830935104 17341214790656573981 14287533414206286147 6156965675294417417 17773057268325189576 8778552530891177789 7637851211722445160 5638281249473304176 6692047619558533090 1270600059260502946 16645242226746809782 3392175613081526195 6119984566256867304 8746878384987327500 7153924330802930842 16868840358853318681 8201677301894277658 4432162627937848686 10860341296069982251 16900204725391681977 11181326352714242774 1739756269563213870 5228688086953154644 5462509670027733901 18026575915970735872 6947082159413045887 3609165104538815939 3356927658898925074 1169732136201456137 1672079217417728192 7285684170749396021 7804871322605053326 17590151193046697122 464829322138899078 11952958977561260081 4876943065030335717 931604437040324701 22120613648783657 7484775741953312716 11193751743624344517 9522690750100653333 17755627790531136537 794599382366018756 12438496771687377435 9545131010371214517 12773724520759177434 6218583500715962648 3004568013218000516 7129932620663587041 1669459766543356396 4334026762410416672 18410012992275204444 11861957720332121245 9335200034385976553 3526194593152236740 7750635341454273954 929787734729924855 28888340450526496 4030543111268657911 4068449139953651816 17180262166018775052 10002950479995666242 5998484740486536523 14778481640714932072 1695608605875541135 18197663122972122233 650617499708298472 7983115957971951739 13716140132699604301 16692295655953505876 17999199433787909103 14193191073900561319 7446304194437419875 14559742136298102751 12232261672659847324 16775694767289506660 7752621787515119845 968143053926172789 14186424867583354713 7865427607155847371 6671750360856490403 5257095529716314852 6537467607621812418 6898082126824513202 1301788970094601389 12918494424448300545 17492803408116636831 14156900730694974883 9150676989534078498 8651990570362790427 18421058122766366825 16175293961693343188 18338180709408411227 5244990522153112628 8924005684089216141 2027414387957920968 13308383881035278778 1173521692091050542 12050728426660581303 1134219571187463897 16279157844695627477 3274199607355566764 560372684415848345 14214995350490961022 5576129147008884490 16420809590086032006 889596340038668300 12798796536132081003 15881640260700212830 1076068919323944325 1709846310612559727 2767490537617980232 10305850562557678187 12154755239292356744 7905199935081517819 16726712160678257721 17484336210545590497 4713725382761172379 12760861516366691184 4673623977561307939 548665359217758808 1653116257731891880 11147941870606645382 3538107035575363894 2320153113969139342 10377967914753642654 2640845754277758654 10651063402000902488 15438073134005880204 13585929454420438037 1885679701948655665 17101389449664384564 533278365170274928 16888763023621724641 14127825427496638428 11379533254820222394 13769142180966997870 16107454847283545477 5586655585731078398 12394631225368787969 5776979419727900811 12224989780660545549 6155481660298863715 9801367859102964972 13659722303725306663 11635378734749671606 4318348083084227702 8338904667681337033 16848950860634004761 15094179039478407060 1544793057156532397 13970650558667558197 17029743641020073300 6936287468115774108 13484138661621249474 12196326850772459283 11075667725688081590 5393256461453256923 3411779540020908390 17417825926967534453 3246185614861725832 14708303288707589747 516385658469923088 16056135544270188754 5439541385753565042 616570250534355274 15088072508820879819 15602937309939391799 12973496312920781359 2360906164667060414 17376226499558103463 14158040443262105231 15463315789584197642 2933979270499972203 2273392532262064162 11514666559893054861 17458965167712540971 14510786029413763314 3571694102503890654 3890087888639174829 9333643478393684515 1055518011925077613 12817817401549908231 18220105016298123175 9189025863263071850 11798713422981715287 13524331721265697945 12623972886551462562 1848172916043830571 6917726695457907203 13676008670059945086 7547671152611421422 3111553088419814510 3916100548429222447 8285773785307149787 2319895430779560233 12397491055399453804 67692626721355231 14541471544627800851 5502028581901000506 16558417592628360812 17640485172533832148 12856962250612974461 2760194641163475583 11280201518939209988 2952116294155501370 16296861257066607549 7267792627766235183 8141694372961625777 1449367809089528025 3669693089047041193 9534978251727511055 15549207244193632428 516197420512899207 11224458745051591540 11211267009824800587 8941820088277523743 327454921921789985 8241840033762400834 9585039849035086455 17698163009785818256 10160072495888608215 425145144036106050 15790102698941406292 389782832015181718 650408010976084712 13654049952950800886 16226601332874479823 18077040044843176735 9497819462444539468 16423210063329234527 10330821830661191421 7768297133605760504 7272432562424572885 2931824534197679252 10565359037163332479 13756545282952093079 12360589661003511503 6803773398969206284 13588332372007996963 5351639879456126037 11393459675979545627 9608494363435095333 11941845065095588980 7810695767771397216 7986295105393672686 5129914917623959270 904235230215156696 5251081753046705232 694224772266431516 16117353409040078935 16628509520195325905 17180177060341627458 1749788568734421326 17749159246067016348 9960517008578319560 3751209064277543381 3463862796444696694 14052791023450289916 7226843897811276320 9955334657399255251 3380466342854531153 13341260613675811369 186
next_genome_id: 10100
next_species_id: 35
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 5, 9], [0, 6, 12], [1, 6, 8], [3, 5, 11], [3, 6, 7], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6286204217803394, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2772788258107761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7643018751810517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6792237502110503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10630912177495677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6502420153107344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3201767612447861, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07998622150410639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9240000275764596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.110329610400147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4724915029103305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3623795427410692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2895320807106895, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1501386297458327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7907700578008618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3720705818633882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27911132082510415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8400740628309054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21297905060881325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0599437110964705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5463111840638437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7636400350752238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537260354680159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0035881859708597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.509648990610456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20530747230596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2213798731411174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27570366200708074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0738295857520446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7701114061372896, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.398117292113127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7913507927085488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338790047976238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8347459258198249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981188082137983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6299515385468937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6907643702420223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18242688193750578, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.508041239169273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12817898464822536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0247778486619805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3704628890049562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6867859887410188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8007659349052663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3022064137323004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7830956013037944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5027198958981538, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6201981179724565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3067293408604287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27911132082510415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7471771558098007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4076995007413886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.56793166473225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19501882628068123, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48565651127009435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.015608429487824083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4380382094158626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1538104364616698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2393857711346368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9813458935963806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.734928902581691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5306871719955416, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1224973044971076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5643229318310784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.536829607615852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0487585819604255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3563904449938355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6259099000253905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.398117292113127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2443941532155263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.849138003706045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4402452470770776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12857998357151335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7922761992797955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18242688193750578, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459653391550246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.398117292113127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306112144614014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166613264228357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7922761992797955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6049981326070104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6834225994648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.505022918751876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.507004291649188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.371196099340123, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09426335633585986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5592136539308028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3453907181311676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2561922339993576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3978813015192245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12399315336648487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8339676800324682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1965263921113395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6502420153107344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5246342673839441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7636400350752238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7952187971689821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.930480983400309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4346982483670337, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0385443793282233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8499907550055532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2840005996344339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0797563564418249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031929314701753, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4258590567555718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771602068275273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5052280168179835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398057934611851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0013005293602415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5246342673839441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6453933115220021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22069994119163183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.472157906159613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4307265706176495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2213798731411174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5947631509993467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5770189846042143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0738295857520446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43541140119677274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04454068470638295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.031129703889308455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0247778486619805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8125142584536951, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9918173300785629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3978813015192245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3720705818633882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22129555456620878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4938366386020832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9631350103266798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3720705818633882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12660606905153557, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6502420153107344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6190462492314737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9589233411319166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3815633394620719, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.754061567663552, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6157969878779845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6312064426151165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27453691119206, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2048293492249598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7863231966437333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3423811950352449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9734994196522498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0618353685155348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4346982483670337, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.509648990610456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5246342673839441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3901249945964379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0738295857520446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4346982483670337, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9643494557456254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2022618485624026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0610568520388355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2957090251730028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229474455269295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031929314701753, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0028661995519044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5503985769071913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8570346198204413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20722507772357063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.047126706656077655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7834068762139996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0035881859708597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4474741114551404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16846416090573468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5719539059915555, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2607848304582495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7308024454581367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46749810697750166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09426335633585986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6563761069235776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.641801450047078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14671113640038347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.769301437993483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.428220634301306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2878949886304192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27847979188521377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27453691119206, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.396306486907136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166613264228357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6574355162809549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2652615776177779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5650540946058932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9878831779032761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2037597699012772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0219792029022855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3769690361210483, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06341213749016761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.361497207899339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7926622157395553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8804234664898992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.017812975098038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6713794477242825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43774435088726354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5016595736908731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0035881859708597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.894883364046021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9631350103266798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4735432738991545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15828901818111807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.205648031896083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27453691119206, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4293337960167387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36514055456985806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27453691119206, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5503985769071913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0244494350202338, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.127903883084328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3113610273179774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.031129703889308455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27762316643860685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031929314701753, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.256560417211515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.748687071382641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19847702027652075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4757415246436735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.56793166473225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3869756572651512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9643494557456254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7779843453240283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.147798334590454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2521952936425001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1437765944600657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.174674443749889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.567604098936617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0517620950052584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3258427410498571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.894883364046021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15410370603776524, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537847403364091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306112144614014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7170602205137668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166613264228357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8902997568354454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5109726553436973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24244186193538314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7473053757187416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5742713517870035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7636400350752238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7009388350845742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.411439371889168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1559260111891812, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.989736739802836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3110839308139086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01007329302357407, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.093814832853755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.061276815556392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7749248703335112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5027198958981538, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0631041403772485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5847702364477592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4841041973922007e-05, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9643494557456254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6453933115220021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.093814832853755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3027001341699367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09426335633585986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0111449104187793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20286532959712483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5083697213988114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2561922339993576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7392359924070742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1223979051932231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29355068081240465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5729788692047487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33896704155064533, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9986620385289615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0165810089746303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9718698850253251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3255175838791427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4475679568112945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031929314701753, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.144120113610516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5246342673839441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8485096686643642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20286532959712483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.702338611235108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.719982575212397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4346982483670337, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.560314189052435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9473696308760353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8570346198204413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6346178480189925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1087730887901683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2244588969461292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.093814832853755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3453985367985128, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.641801450047078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8589649493770581, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08954654859582956, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6955440733241014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09426335633585986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3423811950352449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7912774364690174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0219792029022855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0242011234428514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5063976336003346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1567329799056907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.403347143174717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0084172712369726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49704701065289525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5503985769071913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0188429211412138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3690073577170817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9827963980450483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2419370249790056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0247778486619805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26977747808623154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031929314701753, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.085157246246006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.398117292113127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.849138003706045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152892942298884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7922761992797955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7429132019364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0155023539170414, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2012787075169062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5357603062048863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.093814832853755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9907779377469732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7749248703335112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5027198958981538, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4063822906704543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9673851217262999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2919829521322813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10700189727951048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10906898677282928, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7188374293754536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5352067510059724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4652266693055176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.00648649282155922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20286532959712483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.662276369741369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.569898833831349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.19978902690786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4272190754651217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398057934611851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.661048851746715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09234737302403759, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537847403364091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306112144614014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9789462052236542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5470095517210662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2561922339993576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.748586722108912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.653339192655924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1527176471997467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7426313151282661, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07788144410277448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3423811950352449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0219792029022855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26459836910931545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14082009777777893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.509648990610456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.399074235652038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02925511574545303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.851881576401657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966289709207806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8063683485240247, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.653339192655924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6185180719817767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771602068275273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981188082137983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398057934611851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5810400505541624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3081553094011587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.013349414073687657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.219485363720202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.078228331218605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2441965152371821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9333324660022309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2209425039554032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3414107648249805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6077284961207701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398057934611851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27453691119206, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3023851332178191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010394281698962615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3280781035416718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9380953743729966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8278506000282527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03285043254578901, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7241708559981725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5503985769071913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9756278834944137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18452776718331917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09426335633585986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20286532959712483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1003857932546706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3574565003956414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306112144614014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25016006269941726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166613264228357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0290955745470192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5109726553436973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7723797023023913, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6259099000253905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1367180017458867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6453933115220021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021267807317986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1395082216479363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7922761992797955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8339676800324682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9142941054135285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7257282895510629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8630416665132261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.005610919857551688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1790245777801496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9631350103266798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9643494557456254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6453933115220021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5503985769071913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5878628255076325, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.3720705818633882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2255588476613726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.509648990610456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4630489286622031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.0738295857520446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9111808895240646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6502420153107344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2871841591249458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.42935600376411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3438451511661187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9495944655178956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5220521066010659, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.67509968197681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8339676800324682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2745701307950617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46176171873505184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9716995932772373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5393044666103832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2067895830599561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771602068275273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.093814832853755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4132746440529649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3976443838081176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.025733621088360192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306112144614014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166613264228357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5109726553436973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7749248703335112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6889470730099945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2228443791207543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8071522533090052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3456010790415416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5027198958981538, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08514199298276852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0247778486619805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2141999517553643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27911132082510415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3807663751939956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1246736922577991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0035881859708597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3909165215638786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5592759716826186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.567990806877565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5580068474052617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1567329799056907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2228160983072254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6479988870117652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2066644210910008, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.509648990610456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2821458785707907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5726067124430525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.001185959186966401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7223324214688926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1662367449560473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
species:
  - id: 0
    best_fitness: 0.7159228766831722
    last_improved: 82
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9963
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.23497038032248813, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
        - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8570346198204413, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7021892068121467, enabled: true}
champion:
  fitness: 0.7159228766831722
  generation: 82
  genome:
    id: 8237
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6286204217803394, enabled: true}
history:
  - [0, 3.591282206772639e-99, 3.5912822067726393e-101, 3.573280678843319e-100, 0, 15, 1, 6, 10, 0]
  - [1, 1.34514059165655e-80, 1.34514059165655e-82, 1.3383979898404305e-81, 0, 117, 1, 6, 10, 0]
  - [2, 1.34514059165655e-80, 1.34514059165655e-82, 1.33839798984043e-81, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043639e-16, 0, 334, 1, 6, 10, 0]
  - [4, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 400, 1, 6, 10, 0]
  - [5, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 500, 1, 6, 10, 0]
  - [6, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 600, 1, 6, 10, 0]
  - [7, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 700, 2, 6, 10, 0]
  - [8, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 800, 1, 6, 10, 0]
  - [9, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 900, 1, 6, 10, 0]
  - [10, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1000, 2, 6, 10, 0]
  - [11, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1100, 1, 6, 10, 0]
  - [12, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1200, 2, 6, 10, 0]
  - [13, 3.427467216028984e-15, 3.427467216028984e-17, 3.4102868210436395e-16, 0, 1350, 2, 6, 10, 0]
  - [14, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1400, 1, 6, 10, 0]
  - [15, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1500, 2, 6, 10.01, 0.01]
  - [16, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1600, 1, 6, 10, 0]
  - [17, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1700, 2, 6, 10, 0]
  - [18, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1800, 2, 6, 10.01, 0.01]
  - [19, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1900, 2, 6, 10, 0]
  - [20, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2000, 3, 6, 10, 0]
  - [21, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2100, 2, 6, 10, 0]
  - [22, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2200, 3, 6, 10, 0]
  - [23, 3.427467216028984e-15, 3.4897720591559454e-17, 3.4102240865054464e-16, 0, 2300, 3, 6, 10.01, 0.01]
  - [24, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2400, 3, 6, 10, 0]
  - [25, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2500, 3, 6, 10, 0]
  - [26, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2600, 3, 6, 10, 0]
  - [27, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2700, 3, 6, 10, 0]
  - [28, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2800, 2, 6, 10, 0]
  - [29, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2900, 3, 6, 10, 0]
  - [30, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3000, 2, 6, 10, 0]
  - [31, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3100, 2, 6, 10, 0]
  - [32, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3200, 2, 6, 10, 0]
  - [33, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3300, 2, 6, 10, 0]
  - [34, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3400, 3, 6, 10, 0]
  - [35, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3500, 3, 6, 10, 0]
  - [36, 3.427467216028984e-15, 6.854934432057969e-17, 4.798454102440571e-16, 0, 3600, 4, 6, 10, 0]
  - [37, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3700, 3, 6, 10.01, 0.01]
  - [38, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3800, 3, 6, 10, 0]
  - [39, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3900, 3, 6, 10, 0]
  - [40, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 4000, 2, 6, 10, 0]
  - [41, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 4100, 2, 6, 10, 0]
  - [42, 0.00017073906702832014, 1.707390670317476e-06, 1.6988322671644928e-05, 0, 4252, 1, 6, 10, 0]
  - [43, 0.00017073906702832014, 2.0854250853632986e-06, 1.7362611963896598e-05, 0, 4300, 1, 6, 10, 0]
  - [44, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4400, 1, 6, 10, 0]
  - [45, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4500, 1, 6, 10.01, 0.01]
  - [46, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4600, 1, 6, 10, 0]
  - [47, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4700, 1, 6, 10, 0]
  - [48, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4800, 2, 6, 10, 0]
  - [49, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4900, 2, 6, 10, 0]
  - [50, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5000, 3, 6, 10, 0]
  - [51, 0.00017073906702832014, 1.7073909632286844e-06, 1.6988322642206474e-05, 0, 5100, 1, 6, 10, 0]
  - [52, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5200, 3, 6, 10, 0]
  - [53, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5300, 2, 6, 10, 0]
  - [54, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5400, 1, 6, 10, 0]
  - [55, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5500, 2, 6, 10, 0]
  - [56, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5600, 1, 6, 10, 0]
  - [57, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5700, 2, 6, 10, 0]
  - [58, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5800, 1, 6, 10.01, 0.01]
  - [59, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5900, 1, 6, 10.01, 0.01]
  - [60, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6000, 1, 6, 10, 0]
  - [61, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6100, 2, 6, 10, 0]
  - [62, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6200, 1, 6, 10, 0]
  - [63, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6300, 1, 6, 10, 0]
  - [64, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6400, 1, 6, 10, 0]
  - [65, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6500, 2, 6, 10, 0]
  - [66, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6600, 1, 6, 10, 0]
  - [67, 0.00017073906702832014, 1.7328056682187039e-06, 1.698765041942154e-05, 0, 6700, 1, 6, 10, 0]
  - [68, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6800, 1, 6, 10, 0]
  - [69, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6900, 1, 6, 10, 0]
  - [70, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7000, 1, 6, 10, 0]
  - [71, 0.00017073906702832014, 1.7073910364650548e-06, 1.698832263484609e-05, 0, 7100, 1, 6, 10, 0]
  - [72, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7200, 2, 6, 10, 0]
  - [73, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7300, 1, 6, 10, 0]
  - [74, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7400, 2, 6, 10, 0]
  - [75, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7500, 1, 6, 10, 0]
  - [76, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7600, 2, 6, 10, 0]
  - [77, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7700, 3, 6, 10, 0]
  - [78, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7800, 2, 6, 10, 0]
  - [79, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7900, 3, 6, 10, 0]
  - [80, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 8000, 3, 6, 10, 0]
  - [81, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 8100, 1, 6, 10, 0]
  - [82, 0.7159228766831722, 0.007160936157502006, 0.0712332572500342, 0, 8237, 1, 6, 10, 0]
  - [83, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8300, 1, 6, 10, 0]
  - [84, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8400, 2, 6, 10, 0]
  - [85, 0.7159228766831722, 0.011872597652785746, 0.0848886429628022, 0, 8500, 1, 6, 10, 0]
  - [86, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8600, 2, 6, 10, 0]
  - [87, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8700, 1, 6, 10, 0]
  - [88, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8800, 1, 6, 10, 0]
  - [89, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8900, 1, 6, 10, 0]
  - [90, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9000, 1, 6, 10, 0]
  - [91, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9100, 2, 6, 10, 0]
  - [92, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9200, 1, 6, 10, 0]
  - [93, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9300, 2, 6, 10, 0]
  - [94, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9400, 3, 6, 10.01, 0.01]
  - [95, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9500, 1, 6, 10.02, 0.03]
  - [96, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9600, 1, 6, 9.97, 0.03]
  - [97, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9700, 2, 6, 9.94, 0]
  - [98, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9800, 2, 6, 9.85, 0]
  - [99, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9900, 2, 6, 9.9, 0.01]
# checksum fnv1a64 5ac6fe62e9b48db9
