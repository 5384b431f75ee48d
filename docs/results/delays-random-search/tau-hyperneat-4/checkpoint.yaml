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

rng: 6658118262763972027 18230126151442867565 8116102933657462920 16747536721054100110 3822232292856740012 1086763905719055693 10409291705011759793 4336382311538777803 17963711240137737445 15880082161685014124 3379865413395831559 5507790087017810345 8080488690969816117 8985831003479806708 12883285410757142542 2032826158928380321 7330839118951363280 7432250161805669503 9835730334559524758 3212946533400301414 3142623015836349874 15521625518235299451 5470891141984020884 18182504637338938006 16590166392559753022 15760042727962064728 3566258797886658586 11464763464339019829 9908052965214046976 13766058792536354802 17321688027862643824 4900241322382534557 3416055548169475952 17713518063553360657 5992296652251967318 1007776028572250013 14294706619236429389 15890353486056071927 4268393276070792268 14592576642704525381 6958027034800514249 10456355277958394385 1587361013702579315 8159688848823986148 3899912486864390595 10649199157098403446 15165560515982770901 15484225744506774532 15620067442020064904 8355429130495052763 10976969780252376338 9917234985308222715 11403850266321819079 7050976931679293329 18059570838334105392 6969730295379852111 5977553899710792327 2578822841712752988 2676644499425318042 4800848903263764876 7359420032520486121 16736426918593705670 17081541832758339050 17004954480189958283 9439219295878845184 18084960760563684243 1135874956581072501 1442165170818069423 7482155402175950918 3907140793469403614 15010186084046837602 12270178922987000704 9374418764399826238 14051010758946949068 6075710236309733202 18260973854972630494 7320122322263226896 2869259382053909085 5517865991126366400 11330196147928537330 12483603865687167099 15870515401751330205 14856155702648033812 17361008489951542068 441249541264760282 5718319045442082107 2021381294123086713 17253020137002769325 6502557624588167892 3639634369228848669 12450472611814424766 4625670790825049821 11262176675738488268 7965625178866745514 9814321112897427769 8010080026868069340 16632408137931928367 3158886601159743030 8864064266141165726 3230779360688989734 14932449311938508534 7322494358231014822 11877000157886873085 14628373900444528288 4368728382133854324 17587693600456394970 2423281464087411563 10251105115285993125 11554348561732194400 10625323525717391222 67879667947367203 14735222593430232740 10060194377005863774 8830392283128549076 11807420573189295393 11054966977603116260 6362433216990854644 8851913198417661016 11143376275777808100 15685822032793115074 10075836453886442630 1469349503298705287 14061674822748175769 8987299220960972152 15395180465189813749 7466071809250379717 9968633481756298440 345216474088895537 14125534300702370414 17857791228135378155 8636659766739608086 3039514706941913371 3238835175342174588 2079216800948488747 7957131738391278332 18024116606267703883 1082401564132723576 12098246661134323229 2808423228900687907 13599543382702315421 18025857877024233596 9306769553692130130 18113575943342304813 7068362804755914400 9716842154516352378 9357447136310946185 1100191075631886049 6084282695000783762 8324488410196115901 9088100220692773745 15727264869769397444 14736819409852025970 9558193214883419755 12097970725164081551 4093651017111016910 16260995095125425378 11907270825779058413 12913345990867113703 18138517177559618259 13277906920014369277 3699606869450597079 2976609642365223688 15375820786786563139 13976112286591544861 6913836014693308156 80979390492469612 4594962322038632360 10486614355271122710 10201803726004697437 13112479907280240461 7434697580344194983 14107438441830887058 17957046370353336785 17496162938770384266 17714909502250735085 7680524506235186193 4627997172576029485 13431292616343537748 8536634595982480460 172522852810086544 2094524668506222807 17337193097272952012 9893573232032594212 16048647115801292044 14956319744571514507 9246396806274326834 12814088132238641797 15601734128121761314 14293392436602144832 640262285507916509 1504451088924692764 13435220427226008510 14454832024608688390 2971573383282173695 16384720572570835019 7529470063236757633 12487454459873479422 15771678250782754129 17828263211837635206 16285536206870495145 1608845337709226419 6117066749356871998 7531175149512482093 70258901704839390 12973364161914518998 15517922132978365354 3903152097695997124 7180069529576360825 5618687436136855144 14362097659778678405 9905311525221903604 12007783441111181404 4752728853131451385 28152196853007107 16732850541045903180 12656254516629001746 17062646967254897755 7162093772214010885 7467244763631578496 10012272954236979303 6685788416464778248 9916232483698258404 13430452356035067282 12676567982844592843 16290392596370117227 3666766173721414295 7236872905486802344 16982560888911280768 17611019178105889942 5775501869481734832 17011632768461970134 117513062132412244 1892690503442513450 15318695571900625306 489808711758326299 13667500795487324792 4898028169187436583 4214738917280475870 16905710457150275163 2160373334198467234 12064792992280041624 15138679106525472813 17242217542752842777 7355302934775640302 3371706383194674527 1565029407907946637 672873446843215292 16227718142569249259 2440004911089871719 12851552643910099113 3385732831608838821 17402332200040609777 9471888888425715819 8997157646451178414 16565345021561627441 11462732816399783980 1826210566422001521 4949812178917352475 13544170454243309211 11302455594372894966 2991885560690910637 11268140121265532207 15984397626106768709 17521984569637604336 7682215246122630166 2124016071492381853 5082375896276284524 16043599355262840923 15815129802340584025 1132788994499972260 6875768671856976584 10589688435898158685 7876075428931297674 12081986774031764875 2105677108737012790 2066739270521365359 3147607888545139544 926803572238140053 16737632586385663353 5132553610457535945 12472594585085015192 4068284883059334103 6784791197013331596 4454391540448680997 7917319348799078322 2079258600597566370 12038751515962493451 3045506919870444867 15805166459462282383 6978549680532762903 3040200079486132058 14881160030145271710 8642281420739034709 10558253847440029395 8949216240184648732 8852205251118928510 1900920033873744180 9719986878675093064 13579754108423367274 6087904538666953304 14662110859724739327 5038833637531242233 11151481811286897306 5917464293488946430 15622703505671729291 10088692381245653469 13395543319204088400 13857373160255151429 4705020269546754573 17798893852449396047 7652796300745138538 1758568654699288534 256
next_genome_id: 10100
next_species_id: 84
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 10000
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9475329527548748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08536374548423309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3358005422254762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306032074285737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7812120512493541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13993325727460593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.619247034581955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5985887915594559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9656613420969646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2901315677545253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.034612722365422455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3097395022288718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15256040971389973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08443994235727192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.003228613976305361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3149307326155273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12758010175311685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2896054441018645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8610503329754458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6745718597896617, enabled: true}
  - id: 10001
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7805808822722831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3772286051432592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3014097096399917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8699183782611419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7431825570174462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3234449719994221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06123151000605831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4328654594321657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48136573022042084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592941964424881, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4741624732938272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6383035702142728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6092616003307016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5891512292920658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1824214195287568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2652176686491732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0880683312611239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8581169783488733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7965856451526017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2215564257259317, enabled: true}
  - id: 10002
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
      - {innovation: 0, source: 0, target: 5, weight: 0.15599689938092154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7660068711153121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22731914408495557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6078342611925542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.364991622931093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.764952743773516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.76904373041163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3640595071940744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6458302668385583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.252440822626977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07230558122329445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38855865316994387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6402293093851663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22131872592736412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07977891563297312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28871432098681726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9816970131035576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5303034991390385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48223367725646615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10711642456172776, enabled: true}
  - id: 10003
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
      - {innovation: 0, source: 0, target: 5, weight: -0.44978570200586465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06707290292509449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7050869703018072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04334027478314817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5998069921428713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23927851414193357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21492260425595378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4312402536201285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11081627135242411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7408084456458082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.030645379775249282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4760188131350296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7077995182216574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7665832340228458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12443780314955766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.575400273274707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22094594796491318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7095796479174417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.95397502731005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.985600771376409, enabled: true}
  - id: 10004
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2940879885234968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5262745105903128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986368436441716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11490255955692907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9422184015938433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2981144691129829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8113896953236635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7243340169584909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6160695963499832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006434345744579906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11472367351235135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30272366953052465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09634597353761332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3588574379529714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22674643874320233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15947273178621124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5502886481430886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8030545824905562, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8941930668019975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9901008021463604, enabled: true}
  - id: 10005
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4454550566036197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7625962849291614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9942972527849454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8416710826337144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5245941999077446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10595851401344625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3619319910797316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5186796551045965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1371735284652431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36717149367278057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42910773440052297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9024232741203091, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25165384492985066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1273669849430068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8992479245563219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2935481129698456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3862530822655512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7950090991859031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8738911839216825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9779392171189554, enabled: true}
  - id: 10006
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8655176925192896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48728198016595226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.007224909970139803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.979666519691762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06665826615410753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5604840123170389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6036549179443758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8276785204262647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8538679689914062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8885575696245347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5942584892335021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8489437960813659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6832645851332555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7202964264586753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9810268709985426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2847234340953577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490212338579286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3411390397005214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4449135431529294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6939891354813217, enabled: true}
  - id: 10007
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8122325943404416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9114369583818778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2913323631160112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5413554928334756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17673704340231033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.647678680994948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41370391933688877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2723144289731223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39166248148331806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5762393264422256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03874384337408632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2656328076131964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014836837565730177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9130072176153958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30849146445679754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2988249492360002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9896031498085227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7836454509055386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07106037550942323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11405912777458149, enabled: true}
  - id: 10008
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8636277322121908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4033732772594436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5245067747196606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8894968902932556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12031904305339824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6175835929136959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8480301330263833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4833418315612923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006446239693506994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6421664419343625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2903270905071913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15470265828768204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26232011159301694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6838971074869289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.291094168925669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029507526551914687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6063000294418295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8348765790563528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4605976317453053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7952613269826889, enabled: true}
  - id: 10009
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3124230820917151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3818308245167543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.023581959419103793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5934806637998058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9454585715649022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4986453581229111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7640820302090914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8054755536732161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13965610148970087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023443994100967203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3234250361160045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5578461524688263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18514000395364394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1282915322400353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03970438935042919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7723476689025666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1622726425194625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8664393236486354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3438014929578277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5487337590000463, enabled: true}
  - id: 10010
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5296351218795543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19225145669279953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9952036570177174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9307497882958264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.618024465944256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08432566870986191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5000617897675965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8645413260933643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16870361646888932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8655007734394213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04047141386448416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3956027800209736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17534738658603088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37015573549061465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.043441254833385345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08858695564648666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4700015148567742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9822976648264388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9996155570766885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4882374212031464, enabled: true}
  - id: 10011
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2998280178965338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10033662130313181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3726463280348975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4062340766185848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6695585373682007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809263880774388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.293379830357152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19195216171327667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887405211473702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7694102127364661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23565226243338833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5427886870038767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6088295394979324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4132303182923638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45998998030218896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5896400675453974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04646027617368853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7103392420333017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11555396261244666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7969254913575903, enabled: true}
  - id: 10012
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2583912873465539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.015325216115110729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33907601065888326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3349863687699677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07868852666511494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06049234896918487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1469014301255096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6076285142210973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432953099819144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7164470512103438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06965855669459553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7737040222118581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.015385034330086755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9049413553017069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17621859289063146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4055850688346738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22347684112822397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6504198052775121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8188948420519486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9547762425620685, enabled: true}
  - id: 10013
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
      - {innovation: 0, source: 0, target: 5, weight: 0.032567130944358036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3188840581144812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8882536841793891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.728729218089772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46752167613719875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3958825897514955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13682630149318276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.846676883693074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4831941453038151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3143219082124984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5220816355473454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36199531750504854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.253420050140742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4026026992642062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8738708947442162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3543639855572027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7400580626677655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05726706374391588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35937735308134067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40089443996018326, enabled: true}
  - id: 10014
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
      - {innovation: 0, source: 0, target: 5, weight: -0.27412904528199844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.649426668676343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2507559602501821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7903618563807637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7528324346191628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7272672383793486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.751625969181964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7393208351938554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21150100659823923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6649592476382091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8106951616316018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3798677547713738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8888534436914155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9625371383259349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7343800014003465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2878924070561468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7349865525836048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.621093587451663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1360648876196393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7474000643003527, enabled: true}
  - id: 10015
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7513180261500585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8432607629946198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5228295182006302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9265042097090304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16068893016128194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7779647391517428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21444338587447276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07031282228427616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5883922795551653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8676626685107576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44025972998666596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.010995589591660915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7327098628890865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4355825963958606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11076410770177847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5335746752623041, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3516480861520761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4128210452765402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6780486538395376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9927631731229654, enabled: true}
  - id: 10016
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
      - {innovation: 0, source: 0, target: 5, weight: -0.1585903543277869, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41097476115062426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08337059127583402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07831566802615608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08291575930991257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4302383142765036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6662108721578344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9643530290228239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231851412883245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3748069966424561, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8797129344531507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9392385315822078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8357573211947058, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10535111220196014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9608858842033767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07004283515633225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.288391636072749, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9628166758427952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6090929954057225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33139485002846536, enabled: true}
  - id: 10017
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
      - {innovation: 0, source: 0, target: 5, weight: -0.02536857690127503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9462377614417441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5140059310421459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.580847373953872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08872061088582339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8782157159100328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7065627183994498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9531610941053374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7055153886192811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09736892398789587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5957911888505381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6455862062184492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49904392630290406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3251975043642281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9227883151222109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15170268792287267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34768707280129174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7413661420236972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1141021487538727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9091415334040329, enabled: true}
  - id: 10018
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6233252594958911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7428952497371788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10285876834486163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37091821315122764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3749417104984405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7009775842616426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17435544967475436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.980386873946633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4714587532607324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7193960669286878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.771099700488417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43638041253920257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34407188649209974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3879439002798628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08521221796584966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.856449937931842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8793913352094711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10264077286982864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.166645470297349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8023862018294685, enabled: true}
  - id: 10019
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8626463068972949, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46264062513015425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22322807691793245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6997593021796082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5989658054596863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10594896402422349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37787827283049813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28504124575178746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03643459883428979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.027070243687260298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19205518403482147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2958471941833265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5159779920689476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5338759218891083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3160549628531888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.01768543311265125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6719896614612648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9482424017813882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8188537309751844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08377547012137043, enabled: true}
  - id: 10020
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
      - {innovation: 0, source: 0, target: 5, weight: -0.22141892658942797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.605452027842037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07302382397584717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9116771514573823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10003609254938617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29330784151353884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6611645771659587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8889020993768502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10826277007517193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8994464525091308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8068195316226174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700545421210142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7859828984153796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5068815832359945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37922614399778953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8565084091014394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9633754139615414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9891215795316919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3989538110870485, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7411736764228107, enabled: true}
  - id: 10021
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6960314770141203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7827479349863216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6343494749420591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8508838278297184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3331756522414022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6459015836671811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3980142347954221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9976125638370201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5511608486411128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8508023919291405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4864089567273282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3981865477098907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17160607744953627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9172118386379184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9538713305551996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16254382136698742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6780746487512901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1537635873080878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2282184224988142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5012419812889981, enabled: true}
  - id: 10022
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
      - {innovation: 0, source: 0, target: 5, weight: 0.41183388213513394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.952146871429052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43841425199620065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2737471141165191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9321669091071783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6823346965353214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5236190939261101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4720878382587608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4212439831653525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5547423129618758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31622664362489794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6543819640818282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03838660753128176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03131369585513988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8397314491919063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7758445076527116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19645809705377837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07893473374050175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23189073526345094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05767739327836874, enabled: true}
  - id: 10023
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
      - {innovation: 0, source: 0, target: 5, weight: 0.44489287006215994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5246645681342705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07342761111286533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9172880100132828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9211697599992033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07851357975108542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49656680796854236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5286400343486206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2896301254089131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.80077616913574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18863228638315932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130680922913623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.787679696272215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5766239536483486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0038782886444863607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5609175959586783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7218645233680199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4150717220664144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3201171610000517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6962132305359929, enabled: true}
  - id: 10024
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9282502453219033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52556208546226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18922428111018963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8092574174442857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4824489265279419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4501101777964984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40734883427836377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.699041474307206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317251676312424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39871794037954356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3433609928709156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3983239452111862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5827040891819764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8062306199610978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2984856500743194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44722112022149196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6856706823593994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.81667434332985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2424904495729987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03637738957012249, enabled: true}
  - id: 10025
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7669406888714903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9286968086668896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8534772595307221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34281641995378886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38977083184333905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.588171894049051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2594957590583662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6048807831834968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.108989543805605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4212791965834255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21365923426478028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5320453066356661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6362112845557479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8144789094772029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8555606400557614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2543577132233916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3459704870674176, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9811017965441069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3031175099830261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10626796024765994, enabled: true}
  - id: 10026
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5370343630843388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047927891759176555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7013941521194755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5452819690630235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23759891274999134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6989766134798536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962676992901057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06371522933331408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01944214484305573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38567222469389284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2348210453819093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.625703323140067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17628663763225938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07833849786184777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7311803096276066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6676835816675366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24369378343366033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38044750225923774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6651123209523724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6517228167816436, enabled: true}
  - id: 10027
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4023404766467189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5455996830576193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.029646690249537366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6387873864526681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5243628731577175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5706155769893715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49332341391368884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3039400475387486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3006396121522179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18925598361340468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4157380834723641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44485482980995017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7115018998763212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9080206486423354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7690895754826008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6866344225463219, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2740276783770188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2543200017459295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.022833646543863884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46321092700804467, enabled: true}
  - id: 10028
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7588516189805092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20287653991808274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5019718738565171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1223433290312963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8583257867423819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9059033870385667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.630189832595379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.037216467274180154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4405216823892826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5751285257327996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7685869952734272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4999210788143684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24876727785429997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9537481868325044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7181090578392979, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9113712697496994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7028214192352251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8855886708856455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14901464146744026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11476786238206649, enabled: true}
  - id: 10029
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
      - {innovation: 0, source: 0, target: 5, weight: 0.45753450821423414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7971652438178878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49233034178672175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.727482036582974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6194087507449446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7793360960855518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2347365872362457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9462376203925449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.880451417981077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08376858970592171, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8808102576951662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.925443300549943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3598907488993077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2878470068486172, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4380986432676912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8878668587230987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7631551925523403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7390539142281567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8289615481649386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22938692914126824, enabled: true}
  - id: 10030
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
      - {innovation: 0, source: 0, target: 5, weight: 0.35361866360191496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7686565515642239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4733247640311906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1518983547252568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9789567702103164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9925254753753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008288995978022129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3793279961719327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8384245309492431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07199789425956382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31866123445707406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20542537372654612, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15367031676432297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4479204746626042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4862984831254642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41405098637761295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5621732556061663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4316869287969083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8502763204874548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8608727777565435, enabled: true}
  - id: 10031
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6881234697143546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4608362543621167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7772867179028002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519544331514506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2552190588010683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8367516566106581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2688824140413655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3886635534759484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9743568599299421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2251665361280515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9213289365365458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6775473462478767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38114737908665663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2197196924548479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5204614790758835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9968007630816085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29079885785705706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13582030711870674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4799889998576954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9309704757858766, enabled: true}
  - id: 10032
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2387075955036233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09363965745893488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13646416132335348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20885588051702886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15675778585006817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2755911076158939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5665844413513761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903860298499269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5567826859338272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15452239866022466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1415908767408114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30689492473646607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7665600884298474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.041255221152858734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12234907492782265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9781544219258513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.036747457131121486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7358396271842256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4715217397530975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15587774404163124, enabled: true}
  - id: 10033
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
      - {innovation: 0, source: 0, target: 5, weight: -0.1265899178716985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29478669855745965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0795541865755609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1890927849452566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49650125825286984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14397260284264246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15389103844867003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40099822085069725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7997899156008172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08054537866822287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06467475292114555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.45779804202240504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7367915999562096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7251579681023033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6239965155569847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6746521605661007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8086748895315599, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9354925152747775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11642290739641759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32769992968042905, enabled: true}
  - id: 10034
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4602081030947769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.749766444360296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6291620238739459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.99791400924403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03115465582632715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9803986609712523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3002765826874054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36833119743480447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8826887562819012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22213412174007607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22833701642454884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8522394013901176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5380183704011796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10384631997684446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8395489138889187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.777547525522841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18186708335381474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5216025386502279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16293840118153247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42232453797932923, enabled: true}
  - id: 10035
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6016057219403184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44912327126133467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20322280857977515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011134343858827389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6771649342556489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42279681581222217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08822122200330318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7226364957208669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3262557088683138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5003887400220366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17671038276763507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6132511661578912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7669870310856759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7585368376597066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8416252170247249, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7272867503630951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6585820058963214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808034921101943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5824237621518202, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.547865639526995, enabled: true}
  - id: 10036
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
      - {innovation: 0, source: 0, target: 5, weight: 0.17278133790815153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4897287109440218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5744059107870796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.630911985666933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47206836146627373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7713826234110774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8271195624003134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7449695011898223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9599193232186982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7596584383691345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8533131232365614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.653246980318918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4671105916936784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3959473321478988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5231729772889695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6715672025664547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8597944060545275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35628874578846714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9295779833303002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5014915031647036, enabled: true}
  - id: 10037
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3637628905103478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148466410731221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6263188693132986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6048378751054662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5944293218303602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2630059358152943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6706057157191039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.632173432155529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7572010088520429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8943175369323424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8831215461436344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9998662592408629, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9973880899829863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05551687553476925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5697240482348693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9886231709948448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4898324046112119, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23055047599460243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8673978541638381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24052157451581646, enabled: true}
  - id: 10038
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6572596796519363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30228970656103504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9778448375101936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4324665911351573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37280643777254885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6788877548287728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10209591758011172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3781716934447308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7723588985328018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5329668058900847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05433468888116799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05850559533356581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5107171938559154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8789525848087858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8440354398386305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6682514760394185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.842317908010052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7527172790681735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.363584605942453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4070699760079646, enabled: true}
  - id: 10039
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9873816706941165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3424758425883432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9438933335621271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.393826231901665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7945833850569628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9862754566067282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1943698915587202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8004397235123601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5088179195325535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.652036958163855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.989897707415585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8027625134193324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46333847908645565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8970703067064105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8659730576771836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7235045105391396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7542790206357983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3213047620787355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5512965834738348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8485200840034264, enabled: true}
  - id: 10040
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8234954427032022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.973323113505187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5637162589668545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6367289813979033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5166540445704146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12146870722501624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38924423009678866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32335574102870246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5962670206631466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6399871023157577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1915928710296919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32158514075032185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8983081116646596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8960366518037912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06953080223244412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5829174418122558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7448202442264213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12681814060508345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47650581807067405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5865669062848857, enabled: true}
  - id: 10041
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
      - {innovation: 0, source: 0, target: 5, weight: -0.550864122592861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06398491736877143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12952598399824078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7568411777913728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9216890767328811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.061595687737440175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21989820183150166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6763643436342204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9122055608425457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8090986417010637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3983632928467302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6056557587049107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0573005372715516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4544471810225523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2821973380811271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08766313138862669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5594225596413207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.036876110983836696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2694300820395146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7610754586823858, enabled: true}
  - id: 10042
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6058860953393108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7707365811978635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20343295069789225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3037856722890391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7557451661921095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33641016929215484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6994077399250336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579064922373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902555550880291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.413528118727138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5789786617260058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7242031555366535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06489300330121028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3448687638276162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.822681299073253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1259585740731528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26818822340373205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16872606124206802, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20045211152059705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4029575726682981, enabled: true}
  - id: 10043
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
      - {innovation: 0, source: 0, target: 5, weight: -0.36393109489586783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6391268794368232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0018605232301931451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388349402942799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3137338700021719, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4933410461426677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.560698305627388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39785092794311483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5133715835295902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.029357607259897778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9807653612649059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7651665733270361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5655848521210338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13230623687734533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39805744591197056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9105288138400163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7322610325466716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2989648855029703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16429696383276582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7798472124990419, enabled: true}
  - id: 10044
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5246143321747772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21826490010781097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5058398093184107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3111301031271061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09124038654360778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9097078334211879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01654414597590348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4509924379643555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8824564135257333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8841121618852386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7298675267329746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5794586018672776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15710041481381576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6502340821595383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285767906062374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0975288379162742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6559519955332682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15611732770762332, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3710264898174269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8280680974009849, enabled: true}
  - id: 10045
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6272315074077801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6272087143899614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9218018779773702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8241139820251893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9705467715569902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015506184761819197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529270012402896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3294434355716216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5642434535159073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5148745055700412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2801021853293735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7148983612902691, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12167625081899036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40232399625275295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2779264163814501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19006491867311737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6721730898452549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9389746381236663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056149585694653004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34772804581686123, enabled: true}
  - id: 10046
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6972122272176342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8593420496506947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9578921878023887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880990899890051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9830024744488657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31493235241246453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241031258351651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31539045564554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22223580426489398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.026798745208137076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6585140135692578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6998683707312086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.93172848332716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8221840355830421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20840193595033152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6800370583278343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3415554716477178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07521327619534901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4107916598531729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3795966665902679, enabled: true}
  - id: 10047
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8818004357708418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.005082608784275688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4594354572301256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6557753868899983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.007391864206771848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4109158436190514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3411190794058947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6985657145832294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5195482034391621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41207682881813534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7158653346854948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16711099255219075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5112571430071784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27136782864834563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9112806945044032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1770207478842316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4419287618880967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3925752430937022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8627290853719685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2752750799872532, enabled: true}
  - id: 10048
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9718239661370409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36084128248265634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8339760911010903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7202382897955124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7328215989427376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21989468875723572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3019780073410785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9549365980338442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204063964456723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.335628528371565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.506631269716145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3985190644069059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9354619992794961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1576682787376429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8333760297132746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9123739232677957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8025434745449247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9294629638325274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5169166496876407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7060713146297233, enabled: true}
  - id: 10049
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
      - {innovation: 0, source: 0, target: 5, weight: 0.44367650114417656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9596295731417033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1612806497020225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7469200230879418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8032043887529805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6640096291473008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3631733735003555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19100109767157814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2695650034430004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3467538755245134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4172182535061082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06935355009971178, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09363156306276177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023553121120961862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36582005597765765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9868260966033855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2795080835930255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7591183338852596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7638442902223519, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5449436089915407, enabled: true}
  - id: 10050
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05598479058787342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01703354917255928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9272256959391743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1621768069183589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09841202152577355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13703466238518902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26603579348127515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.612355132334895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.448973003859763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6861980544089405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5945582112741772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7135210222967201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12545453962404873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46921556262323505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4359134094647783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24119438302618312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5072997457404187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.046921945699629486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5357225241343648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2386363355051775, enabled: true}
  - id: 10051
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
      - {innovation: 0, source: 0, target: 5, weight: 0.877438093927557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.013149088697072653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8954821523261762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47615139549110186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8664351070672995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.89983007783882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03215733789167463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1724376500661251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5041308245054288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8624225825432354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6469346786890418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30707933534261445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7717682994035773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.018689954189025526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7441522372580269, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8128895623756953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9496931290596262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27268766410430056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41625528187402905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7193593046781555, enabled: true}
  - id: 10052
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7844146446338853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7815524793014266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043980353867663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45194735980243217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8064292470436083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22053919426077906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4255444241700508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04796335497672266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7186263333635894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20167177701294747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3546615246699265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19974238316685544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9954706204012065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06180237259073773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2306471882350103, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32085387658698905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8840016068546042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10243322018652967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7043667525875832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3079835305930583, enabled: true}
  - id: 10053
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6544257947283945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5974606429857978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11877073729672016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8831604177821666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8185566426716033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954981811915441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31379080965409045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6340045551238833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.726898392033321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9650249615890927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4606996545765749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5141698183643304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3053539473196416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48465545493180984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28561153529212446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8541007628122135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8299014323746723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22149769995206792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4110962272476826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10937841307137086, enabled: true}
  - id: 10054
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5391088528424246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.045567755008312893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2390440032756127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9168828529961939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9369598235271552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4578566560256625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3433889920838824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7794224224284196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5194476404456139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38947021402610327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5927067074272296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6139824077485192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.716299110392145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8425599363703427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6667667828166022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18631743596191352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3604402355343226, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.004366461282355738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5741073532548395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6922910918005232, enabled: true}
  - id: 10055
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6358337397728755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23133355515395726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4814625415197924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2675447989610116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04166767509490121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2507749229284155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23065686417211384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.130917386733038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23791115999650092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7016928772608579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6836378569806285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09822686079421472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7451262416123918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9241262383839794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5022357742775854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8507898471368067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08193828325183161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6513390663465541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5815742855610206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05053552042734899, enabled: true}
  - id: 10056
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3563852461032506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3912035412408186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.036355223348865096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25482660574934357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.910859919946958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7245389614003506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43239170071468225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8978515740479414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12031597450536635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347575597171679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9274742066137174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6598252124205313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8308905091293957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9141919557932847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6089386874518972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6613882323846048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3394887087490648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2938271004812112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1579335049436461, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8525471345158298, enabled: true}
  - id: 10057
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
      - {innovation: 0, source: 0, target: 5, weight: 0.013426823322407522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7843038547006025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18847157519717306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6370880594875492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9195068775088708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5214585632534838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42326907049645657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2661522526815274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4674408142865918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11786236178607656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6482903592280818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41354710570509967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.819623995093401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7688700467917893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30948960416919924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9867804210089035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.030483704658302635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9752736989652919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8536991161714231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5957778477595594, enabled: true}
  - id: 10058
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
      - {innovation: 0, source: 0, target: 5, weight: 0.19059923864314632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08490785884237462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014179100971711378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16155595734327832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39784179059112357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8933644153789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44803221245798786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5202578041788812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5628243058178604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6516579704364078, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2951941346287359, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9712259805809236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7557996869631336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8460726882790452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7179724077561598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6606008699001629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5776301443562675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6079689676207929, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7871635925118141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.004472553520754152, enabled: true}
  - id: 10059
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6436845266112698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8213416999441026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20913452244461905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7628963983020856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3700008057749211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21516479078607387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00820871348845853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014118535950081279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10481042681665853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3867921458463335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7490192116360161, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8187730794828072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.00031911394527117665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8567767864553497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09837555708718826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07096991936781327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7160204460367561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6483639744637901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37305780106299835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41898355366750595, enabled: true}
  - id: 10060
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
      - {innovation: 0, source: 0, target: 5, weight: 0.30415018731467325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.490375240486308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09463139819857291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5055922717813379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7163380739256953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5372947979349549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18950849778074308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7322135425939744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.00885465408690922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7891279618950748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0012760531967423994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5424157388158259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35950085489613626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6066300659922403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9301804930472215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02802832194848648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08419189019447826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5928856393198165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.518575203338612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49617406604926906, enabled: true}
  - id: 10061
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3673957792568876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42713868275436506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8159923853701296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8057204494020571, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7588378417157138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16488816374006476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05786256305807491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17961571589405212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2086072810488684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30452122268566906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9215774329079378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47801968042725385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33885147775922553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6882839608754434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35583517140541665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9298246273989936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44352526383928925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2157407052907383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8332344407597456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7593689860624075, enabled: true}
  - id: 10062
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
      - {innovation: 0, source: 0, target: 5, weight: 0.81533279241058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7504233925562651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8699397414439016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.578833106330868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6789583245344641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9016093599711967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7822954108429083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20600354396793175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7108989955504279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5418232050654836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25045701772058626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21055277232533065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.669332888408168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.596002044787715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11481615547574431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6308033363960941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6791985337740807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15010539034447445, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5712880391385218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.028425017685482556, enabled: true}
  - id: 10063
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8536456758798936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7671857434455482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17385175125806063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4147511798304846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8490538942674573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4879924133943019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04042580508312654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.025791004656127603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13149447099573908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35630225046766717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03564899537547683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7751700742779588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20957163181270255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2916989854527037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9753670957680713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7008936796443923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8045085443531557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12329864870050455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9881251416721537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7941270007506265, enabled: true}
  - id: 10064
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6387351458891974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8007340728949637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9240168625590606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.805695250672656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17820609150352174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06521626844674233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5235965721071167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15498886955504476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8653768473807857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15119928251508719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44928546291608096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9167755603528915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.607417231346359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3208071072552856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8588965600156944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04085490155445726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22186073779458249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6427576245719404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13005752933773773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32845500811517225, enabled: true}
  - id: 10065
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
      - {innovation: 0, source: 0, target: 5, weight: -0.25483369882616924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37328080756420845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5052589694617244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8201547669667062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3213943281331755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9238802718102503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.049629964298996576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6798191487711904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9302661035435771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8157075647121639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7533531982341652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2716859456010714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5510931338824432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.875811593203484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09721450483383798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34940295829206947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.971199648821542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4879251894687828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.025235868412343487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34278471782254427, enabled: true}
  - id: 10066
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
      - {innovation: 0, source: 0, target: 5, weight: -0.039221389343611524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22195233177011464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35535443730858907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8346477800491352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1292069074354405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7165310701774774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36550836472409576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7415915263442077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5837937539376126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.707995588975139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7823170001742183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7584718647337056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.613171275648331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9739827539988559, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6233959683484209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8157391492679227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5856050239008246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8533810217172786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.704905063780217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7439706582345764, enabled: true}
  - id: 10067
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
      - {innovation: 0, source: 0, target: 5, weight: 0.07165109508982748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8916957630262581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07569862152434159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43629212412263363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47136835444159675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9158601282706729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.026499689171677332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7768049125542129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36192499843893766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7301021401545416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9988253145474228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19868309915461402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7820469454276202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5180255555149755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4924855149106844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.618580570521081, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.022760601651137247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8282915997353111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1947305360439482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8754004966567215, enabled: true}
  - id: 10068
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3115783833597128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32783889899190544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23553688592467048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6493092399998015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5593780896178184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28845881055688527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9220818114001126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9583974898198253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6829108122378573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0453235319819405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.256947054575019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08489042899335586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8832513315464898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39566931507475633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.042979139364501595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6790000161679322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11272405391756357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.011160429515657988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5493883724971651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7341820191405135, enabled: true}
  - id: 10069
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
      - {innovation: 0, source: 0, target: 5, weight: -0.08906155526413029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03743781559279147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.884191773744639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16999247746169743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6996304871375547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08206182380044624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.571452271570658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12318728006695778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6906431292906832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06274914197714532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762548273730255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7409869146747845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8234895992360742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7347819702521576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.842684830645732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07779030659343422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6249321482557615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30025586344711575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5303562796330281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7480442514298122, enabled: true}
  - id: 10070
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9253089770184033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5597611023706452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8946424083396645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5481663353025374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9256932764545442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15951029695948504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16655218355851464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4597285024890503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3727649659224461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9742913576915646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8944729272485643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9294983443722431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.54312020315443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10177326422645061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3867127707344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22020378672127983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15479002449852186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8392897998259088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5929007045698955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.319479532821592, enabled: true}
  - id: 10071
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
      - {innovation: 0, source: 0, target: 5, weight: 0.10522400893164696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06605429456206546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6496175868884011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1907947992218335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9981747321676051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09232682818787019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2990362193689675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6256282112954958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9495528883066369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9379722464582869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6740837410209477, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.607378517934489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9024753351917552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9054289342595134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9322158604220505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8393621060709286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29395901944949454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6210477002628585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22440113454037314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17969349098119514, enabled: true}
  - id: 10072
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
      - {innovation: 0, source: 0, target: 5, weight: 0.11590898197842714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6390545453382257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.053024343688873765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43470667149201403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2201226829398104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06818399303124689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8928253634155627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14764545113765326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7008692106812195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9251622405966349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4304138981889647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9018110465128704, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07377453204977158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23958031615721187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285290741700649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7421352505001924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02016072943393188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09317656064927915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5348655550699433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9405897770929195, enabled: true}
  - id: 10073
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7323792331913797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25882179730565835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09820271674613057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5537182750667407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.313894084649343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20950281936087212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20921515007269753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7916000859102037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21281023335982185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3218814078429264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16914089390899245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.031079063961493514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9385247022886705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3997134222341714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6588898631378532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7003548025727926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9876712371872307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060719765953751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8107266447880122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3784108973574698, enabled: true}
  - id: 10074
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7387175084605602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5565924129393158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32614098942547565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6883367429231972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09498006729235686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21135169185126057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9110860214552163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8736394684165323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19260781576198327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335982640100728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6761805306413811, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8443122805116796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13759436708978812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42583224507849216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7816307827083251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37208178699716954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8448501985820209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6324829364684901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8286540321118767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1742119747608326, enabled: true}
  - id: 10075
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4857072918678331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3118140504609548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5931956105853287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09557243909507096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4572500135249493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864169354145921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34627987794105186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3172478060710744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.702619080435797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8467644491120052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.642632608521031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2706802101673176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43752280957348044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5359834005335835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6100473867575207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13002589614209503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19509354814355362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5511041741029026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2508818832242967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7847795229367551, enabled: true}
  - id: 10076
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
      - {innovation: 0, source: 0, target: 5, weight: 0.018303843866174896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9577560546280113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37326728466673753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6568716693565873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8809241058451192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8700122778266928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.594960095938371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4557436151832486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2627263863679523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11936925857642433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.774868330101945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23175643193367046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.028298853195881435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6962973764836149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9592647013705851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8327191092217858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48576213199321283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19810112009730618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26645109710513903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7925349255446048, enabled: true}
  - id: 10077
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6495060469113092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20083751270257988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5648759247527306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16642077057881544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11480620723170065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17691158515520145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07692005642340738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07154970822941631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9334556386704653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9608966423686014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.593617252814084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6282825227913085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7567482348917081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05067771783117614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9821504200296205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3740366411802709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8248572793618236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.552856330229432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7555895225596141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5641551387961425, enabled: true}
  - id: 10078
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9245594043567686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5821906127740055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8482463060653083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.205171014420926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3885478201464825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21451280096408132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5323735224160013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053495881979366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41824277373589336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3054702788999273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9124997624622322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.49722530934212417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7351046662876581, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1567565478684978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4834572667296657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6809840860979788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7816238855333915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8138234972419875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34688886265510877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005823389623264674, enabled: true}
  - id: 10079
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
      - {innovation: 0, source: 0, target: 5, weight: 0.678548754743129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23817143363847104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48820965693541174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.607552409935002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1839213875087331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3580895981352059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.990561620620912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7986322670107706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4806900183479226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3112768365804772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6555163839357656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1812843574947709, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4517520290157222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7138712333438677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9512261717849302, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6782318828094533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24267637531303587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8548234849850678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5382551061074279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2794209350423196, enabled: true}
  - id: 10080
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
      - {innovation: 0, source: 0, target: 5, weight: -0.009274869715621525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5800806682588129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05967569155785024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23800756413207846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7690905267547314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39652270096365316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9392730988926161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08054246597927661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3997876399926725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.025245062769676307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9437216270472215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6857585115390414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2958559426824807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3151181168105781, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7849030760379854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23808113828136057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5769784447678685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140186592661891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3960356117847268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2283895202635573, enabled: true}
  - id: 10081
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
      - {innovation: 0, source: 0, target: 5, weight: 0.48573501105784733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.421330627105583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6004549155493546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813009431328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.344204504703542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6463563748167749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7993400743041155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9296130759886223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5278832764986652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11330733089091916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06884282361723404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021144568859988944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7622426811323395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5495258912615448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5725037147531136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7408368904564175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7265636044556254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18073922160342382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26946997380571225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39075492338673024, enabled: true}
  - id: 10082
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6445187570657946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7752034357519859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9751770680856415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11948009052152986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00170215697097853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20549602429388258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.908696645521744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1857257676348083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9996268821511525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9883003985728516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26591636383194994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8899641430381522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2832419263509305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3211152045400727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11652475601135026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.329905159035341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4767960657669901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3320334975777186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3033266007971782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2951244124520773, enabled: true}
  - id: 10083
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8594528340990599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7150554846149118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9815074156939412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7019094032198796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6551790625833374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4207436555121875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2815907999009315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9336826088859138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720082332447678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7465976506939476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5711673370296104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07247027737111211, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25729715000695896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2401338791983505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06476208958990748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8584522104126979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22962367641639392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6771457756779407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5041752654123004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4945554565923378, enabled: true}
  - id: 10084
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
      - {innovation: 0, source: 0, target: 5, weight: 0.49245312974952604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6392321395786458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45249929265876654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6748430714769353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4797298400769765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6699796774540752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6690686481381081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18931385711672433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05791018665130232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25205338737922056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9565719615028918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3438171947418789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16376823444718847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37896809161721845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2356832270127045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5624257272334869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.010912092427805442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32897474796073456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9721601741665948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6685886641388163, enabled: true}
  - id: 10085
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5109833529057843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9471485086513158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.847843641708252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23314521444148006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7430169376319491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.623487099759866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6155963947739174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6074483208046633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5406608409684626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07254139272074789, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.045593609200310414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7263989572873415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41600622099475726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3735297108877622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.892788830734671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9344854579068123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4300996216238533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04425888364827357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4296390529510936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36920592478053593, enabled: true}
  - id: 10086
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7596173848846879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5205730280029239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.411257866281485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4206675843437473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6373083359951659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9517710908450807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6565369630578863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1679918843573005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4083349478190761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5483468130923168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6311094756886724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9074028845844817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07424913350317186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8887895461019988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1678478257104974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.533158828162954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04508197269921377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3940179355132607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6750540085425287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5029200102969933, enabled: true}
  - id: 10087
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
      - {innovation: 0, source: 0, target: 5, weight: -0.24354556937688887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3650056272201536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7105265436174464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40846762307037077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8922619950082418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47406600688453415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4088384476500684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9424666766163177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1919105677155839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004620180889893577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2695830968687998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.617352265955927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8174389581807868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8084056104057731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08042759645347153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6610410119716728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8365123077566221, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49159715237525203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5366203895180193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6188896496998022, enabled: true}
  - id: 10088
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2021758776206135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08266985749408384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9249547184802542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45998126608476286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1991634458944509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9081930038484811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6738896793731248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5925152716912403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11562746488963938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.661264046404584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24296375844048224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44815835921629765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41519345262184415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9257172184223044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1471254849004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6725777838042228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.981330019203897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.819821335221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9542310482280216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18344001599438453, enabled: true}
  - id: 10089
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4309296184016076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12433267299516348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8489738402411249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29911310354560205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8500443361896963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.531913178992629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9428062632432812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16649871913512881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6258522872077803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.719886509499527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08392659053775398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9438711579801122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4006077439483555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5279235689704895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7472593569300101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8011612951259239, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13398864588877202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25884568076715886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3811888728255466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18431077467069024, enabled: true}
  - id: 10090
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8115981516208965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8240224008001937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20262717765689375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38502847225315273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8474712558481667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5349202567707549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43923313752280957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43856319600178795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.586514846145241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4781382029927155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3613282942007814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49056394350417376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1084515144347673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04991510694052659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10972329282779603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5519115804182038, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9060936317394721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7628661021839467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8995806693766395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69156642270008, enabled: true}
  - id: 10091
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4037498689496717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.045622451320427526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.861964494320616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5415556204275762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6712206424945235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7830317391574118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35934909089166234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8241506352655654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19807249721492615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616806710749628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6064728958782852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8523427277467632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7508023470530587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44872849296219264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5073394666922617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1920739194960488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.165350401886599, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4836613807664316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.026600664049487577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24992427753103885, enabled: true}
  - id: 10092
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6633553554763676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8523894594346695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08001159533817859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598273114207652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7205683381386294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19271952413712756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8806759602009229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09291044997669107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.596723260727376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.50696570626792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5917682426124284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7591799465951259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.006057915534195546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7751278254439133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35196129447994284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3750339688602433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21470794391876002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8444326845208296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21436812101146963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38084402147067986, enabled: true}
  - id: 10093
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
      - {innovation: 0, source: 0, target: 5, weight: -0.14603441166993059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053678037392250744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157574003989049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5905647237825593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0794823924452921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9195007480111066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18879733568532342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06651836038696013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5886845474643538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2578883153604994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02666927058367663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2851195985537256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9496061309835229, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47464709567406427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7262663352624568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13677074610256512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6076168707875169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5644228023746924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9624649892455415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2366103523631362, enabled: true}
  - id: 10094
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5576336211911619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170637950202848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09061416401115885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9612402919301617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7083077336823114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2326117006746271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3455109357533055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06632619831587117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5316743837809901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9618422574917982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7117401913865504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.62667567398605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03987721051550541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04100299508945526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8482043674986046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6720448519319588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14070975901107952, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16207859357707455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9909291415583208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4765573304767463, enabled: true}
  - id: 10095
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5405584591973449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15360726600132746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.801332114584506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4669215017499211, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623005491261528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23007310546368598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2459359225180291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34619873947164304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.853970189136803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40318786264886786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007763004979409516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4255824011083089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04435783504754487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8983960326232046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8137825433799697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5184302064619375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42014979009549736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11671706522581693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.625903107626324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03133133096189522, enabled: true}
  - id: 10096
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06514149100998545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46489017178058334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9241637443192736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5483803574433737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9684384378321085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24197678144570278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7547620374528319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8741298727217766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3657637099787203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5605141338613033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32482004909532813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7035304301165792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37392537930849823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6944289916033382, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6372630643520301, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9082457364037322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27147983717845636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9475452694842876, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6042025675502665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7102408046203894, enabled: true}
  - id: 10097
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3200516468078536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6206134071930398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.400439616163792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5666108333635083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.006645984105418723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38806055814233686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9958898422979825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7820231585096593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39797233083885386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17613148500926878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6946687522505044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11494343918090899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3911134217382255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03058118057603454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.680576185505865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.024468315409808872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07510532169399697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6244792660923586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42697884633239425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9851270078102292, enabled: true}
  - id: 10098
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7535601227211424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9501841058514289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.778320126221502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6925956146499566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08306629065235138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8452215093964477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7706832181861281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4503027112406224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14360949863745098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.032137442090877766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2499023521552639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35521053140672976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06402129804118362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5707532720195956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0488300360731706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4179941573683714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6695725633246501, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7837711516017103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24519708588289957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7428689145697709, enabled: true}
  - id: 10099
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5844367171158369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179872200455353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2707171059140481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44223949695008025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1979744100359777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15614072573467297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9041923027013403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02386952741636139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17277666286393578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3941043606629604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4082960361562975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9797582568650922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9017456791297265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0072309065966817965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8582817175905169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6309738063193833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24936296889775988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5110432328538177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49987015302053583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9320181140942188, enabled: true}
species:
  - id: 0
    best_fitness: 9.247710717079302
    last_improved: 90
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10016, 10019, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10031, 10032, 10033, 10036, 10039, 10040, 10041, 10042, 10043, 10045, 10046, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10064, 10066, 10068, 10069, 10070, 10075, 10076, 10077, 10078, 10080, 10081, 10082, 10084, 10086, 10087, 10088, 10090, 10091, 10092, 10094, 10095, 10096, 10098, 10099]
    representative:
      id: 9945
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
        - {innovation: 0, source: 0, target: 5, weight: 0.9282080296785253, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.12853627973637827, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5284064772120027, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5345005177871405, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.920379429265725, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5228337884995387, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6822579917601068, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8267351236487339, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5643320438240818, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9495149341893501, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7879686837323641, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7496788600079034, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.29494191059123653, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.044215709509482615, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7185845082162376, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.025706849819346234, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5528234361552409, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.061037569580049134, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.07253688599814545, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7114601529735529, enabled: true}
  - id: 1
    best_fitness: 5.045234774094884
    last_improved: 4
    created: 0
    members: [10015, 10017, 10020, 10021, 10022, 10030, 10035, 10037, 10038, 10047, 10063, 10065, 10067, 10071, 10073, 10074, 10079, 10083, 10085, 10089, 10093, 10097]
    representative:
      id: 9946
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
        - {innovation: 0, source: 0, target: 5, weight: -0.34624528723389925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7815682052484656, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6876991225698237, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.42138537363980055, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7501293894421346, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.04213272475286267, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8107036267435084, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8422451027686173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6744510908762433, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21223067087986514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5679320072719041, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8295576946629886, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.36585310967460205, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6374054407907956, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4871112928033152, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6011557097506581, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4097088141244747, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.47797455873090633, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.013639828243426466, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9781245659322289, enabled: true}
  - id: 75
    best_fitness: 0.8265961680777635
    last_improved: 96
    created: 90
    members: [10072]
    representative:
      id: 9941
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
        - {innovation: 0, source: 0, target: 5, weight: 0.7698961208226556, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7286805692157958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9890121366702913, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.47844179314773516, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9212811762628013, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2520953269626398, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9461362819190171, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.16772403973085726, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2144063458946912, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3955746099554778, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5401770213889501, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.025185321216958823, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.47161108540647767, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5898134133907666, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8104768511346461, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6413358460064797, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9910239458755012, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.78445725382978, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.892548444042867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7358978256924551, enabled: true}
  - id: 80
    best_fitness: 2.3584142901450873
    last_improved: 98
    created: 95
    members: [10006, 10034]
    representative:
      id: 9923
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
        - {innovation: 0, source: 0, target: 5, weight: 0.9540048464920317, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.23099146628852352, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3171830879617328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8711571198727643, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.820192123686293, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.571540926757895, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.398030234078109, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5947657244770921, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9317109094592946, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4492912033869201, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7132029864187321, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9763594838429528, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5109042120785889, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.12940024659958804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6732290205173805, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.17196684087861325, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2781981443383983, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4079207831244609, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8457400543302722, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.12114971187259038, enabled: true}
  - id: 83
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10005, 10018, 10044]
    representative:
      id: 10005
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
        - {innovation: 0, source: 0, target: 5, weight: -0.4454550566036197, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7625962849291614, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9942972527849454, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8416710826337144, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5245941999077446, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10595851401344625, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3619319910797316, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5186796551045965, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1371735284652431, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36717149367278057, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.42910773440052297, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9024232741203091, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.25165384492985066, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.1273669849430068, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8992479245563219, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2935481129698456, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3862530822655512, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7950090991859031, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8738911839216825, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9779392171189554, enabled: true}
champion:
  fitness: 9.247710717079302
  generation: 90
  genome:
    id: 9007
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
      - {innovation: 0, source: 0, target: 5, weight: -0.08878179707064149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5950329143294892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015725406146568144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3671768071461481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23089589756980589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9109567625766366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3727968438160525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7720343229693782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6874380357942136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5640866107470885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12763313017314948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.472527375807698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11545715343743179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8318018766503954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457062238862639, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44889945189583713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5651446715729724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2894385092302598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3203902059038686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6982095088042661, enabled: true}
history:
  - [0, 2.8910152262457127, 0.047841719058197354, 0.33856638094353664, 0, 52, 4, 6, 20, 0]
  - [1, 1.5635909585813188, 0.021091531240926074, 0.16419452179176797, 0, 184, 5, 6, 20, 0]
  - [2, 0.07894240589776272, 0.001040355653174584, 0.00819137247603023, 0, 276, 3, 6, 20, 0]
  - [3, 0.008251925417598708, 9.632153550985673e-05, 0.00082523269165159, 0, 367, 5, 6, 20, 0]
  - [4, 5.045234774094884, 0.050536106204175396, 0.501986563359637, 0, 448, 4, 6, 20, 0]
  - [5, 0.2717612699560974, 0.004569603824811586, 0.03133100622023409, 0, 545, 5, 6, 20, 0]
  - [6, 0.7516107653029404, 0.021227252547356225, 0.11877540564763076, 0, 674, 5, 6, 20, 0]
  - [7, 4.540201358617094, 0.05092984613216463, 0.45451316761910504, 0, 719, 4, 6, 20, 0]
  - [8, 0.5373312978964175, 0.005373916362329468, 0.05346372859592165, 0, 840, 3, 6, 20, 0]
  - [9, 0.6264835546379695, 0.009671365450708288, 0.07063577326457121, 0, 958, 3, 6, 20, 0]
  - [10, 0.43124132398401527, 0.005340720464890802, 0.043756516601450045, 0, 1061, 5, 6, 20, 0]
  - [11, 1.3940924919730044, 0.01499629368809613, 0.13884166995792707, 0, 1105, 4, 6, 20, 0]
  - [12, 1.879016230625392, 0.02955513909414971, 0.2009843625586069, 0, 1230, 5, 6, 20, 0]
  - [13, 0.4935456783123932, 0.00495004551957922, 0.049105883547229584, 0, 1321, 5, 6, 20, 0]
  - [14, 0.5584752834930622, 0.00558480416754472, 0.055567583942935934, 0, 1455, 6, 6, 20, 0]
  - [15, 3.3345930973686224, 0.033413364543911764, 0.3317814347166751, 0, 1564, 5, 6, 20, 0]
  - [16, 0.5434197621139265, 0.005989419137272638, 0.05417003902808342, 0, 1682, 4, 6, 20, 0]
  - [17, 0.8224671393116362, 0.010427609673555382, 0.08247140657705647, 0, 1724, 5, 6, 20, 0]
  - [18, 1.5032129845046636, 0.03888034467366947, 0.1885646787284791, 0, 1861, 4, 6, 20, 0]
  - [19, 1.1466356701120088, 0.012605318440905471, 0.1142070314093064, 0, 1910, 6, 6, 20, 0]
  - [20, 0.48616530939732333, 0.014669903896213397, 0.06670742621945258, 0, 2023, 4, 6, 20, 0]
  - [21, 0.001321080149014029, 1.614763596341266e-05, 0.00013222464483697937, 0, 2115, 3, 6, 20, 0]
  - [22, 9.20497404365164, 0.09221397738362282, 0.9158674825967953, 0, 2206, 4, 6, 20, 0]
  - [23, 0.011286379072907284, 0.00015897587735844566, 0.0011992016617511944, 0, 2345, 4, 6, 20, 0]
  - [24, 3.041591844293115, 0.03933904394814516, 0.3095627752699501, 0, 2404, 6, 6, 20, 0]
  - [25, 0.0013167907975379504, 2.571069477187263e-05, 0.0001485541093350807, 0, 2595, 2, 6, 20, 0]
  - [26, 3.5858291851247728, 0.0389963340177844, 0.35737549477795927, 0, 2618, 3, 6, 20, 0]
  - [27, 1.4323547765933584, 0.014903133637756116, 0.14250531410253972, 0, 2778, 5, 6, 20, 0]
  - [28, 3.275912500216473, 0.03565758783776357, 0.32689506724817863, 0, 2875, 5, 6, 20, 0]
  - [29, 3.7454405478432777, 0.06164841411371211, 0.40995110690356523, 0, 2944, 6, 6, 20, 0]
  - [30, 0.04839395956908299, 0.0007385203561085514, 0.0051539419732226244, 0, 3019, 6, 6, 20, 0]
  - [31, 0.00019804504740967766, 3.8607680076720995e-06, 2.213019700124752e-05, 0, 3111, 4, 6, 20, 0]
  - [32, 2.3592806976147362, 0.02408419688690574, 0.23474545677523373, 0, 3298, 3, 6, 20, 0]
  - [33, 1.0393523309934447, 0.012971678926589498, 0.1043657945657051, 0, 3304, 5, 6, 20, 0]
  - [34, 0.3489366634634465, 0.004253909150571766, 0.035400365325594235, 0, 3407, 6, 6, 20, 0]
  - [35, 2.8026897372323485, 0.04198270969785489, 0.3101984819831688, 0, 3558, 3, 6, 20, 0]
  - [36, 0.03840922406817637, 0.0006498528506486294, 0.004494701648188487, 0, 3642, 5, 6, 20, 0]
  - [37, 3.6300175219932185, 0.056206648423982125, 0.40501883488839463, 0, 3764, 4, 6, 20, 0]
  - [38, 0.0028161834370114026, 6.46418983912454e-05, 0.00035418225414947374, 0, 3801, 4, 6, 20, 0]
  - [39, 0.002064334599689518, 3.9735536467127846e-05, 0.0002318515287661586, 0, 3954, 3, 6, 20, 0]
  - [40, 1.6110047121212763, 0.02232535713466548, 0.16422938838651438, 0, 4079, 4, 6, 20, 0]
  - [41, 0.41203504774285615, 0.0041428237057291005, 0.04099486167069046, 0, 4132, 2, 6, 20, 0]
  - [42, 0.3943658956390412, 0.004108819159323723, 0.03923198979650954, 0, 4222, 4, 6, 20, 0]
  - [43, 2.3775284788629403, 0.04696008650814663, 0.25646278388805854, 0, 4368, 5, 6, 20, 0]
  - [44, 8.750622197702778, 0.11913440046841328, 0.8892325907217702, 0, 4482, 3, 6, 20, 0]
  - [45, 0.3943658956390412, 0.004170829814976206, 0.03925270945900449, 0, 4580, 5, 6, 20, 0]
  - [46, 0.7636110206096518, 0.007689320267113371, 0.07597480421387885, 0, 4625, 3, 6, 20, 0]
  - [47, 0.22466409434403767, 0.0022593197556589287, 0.022352875743897906, 0, 4701, 5, 6, 20, 0]
  - [48, 3.0306387733994926, 0.053938580038443575, 0.37166413863195713, 0, 4829, 2, 6, 20, 0]
  - [49, 2.543945432193751, 0.03675236032743498, 0.26651507366196386, 0, 4931, 3, 6, 20, 0]
  - [50, 3.4377458700118544e-05, 5.247383026115841e-07, 3.813361810392548e-06, 0, 5067, 5, 6, 20, 0]
  - [51, 0.7106214461491989, 0.007175416449662305, 0.07070043331807344, 0, 5118, 4, 6, 20, 0]
  - [52, 0.16545428286083338, 0.002124316594474234, 0.01665106934204438, 0, 5272, 5, 6, 20, 0]
  - [53, 0.08500935771191559, 0.002065229592229775, 0.011787069162553072, 0, 5378, 3, 6, 20, 0]
  - [54, 4.5375218334604615, 0.04539814161752988, 0.451475450323533, 0, 5490, 5, 6, 20, 0]
  - [55, 1.143076508322482, 0.012729418635036944, 0.1143004833033253, 0, 5596, 4, 6, 20, 0]
  - [56, 0.12162768047902608, 0.001218826531461427, 0.012101556465555052, 0, 5665, 5, 6, 20, 0]
  - [57, 0.046999031405676274, 0.000642672885036249, 0.004812554931283118, 0, 5779, 6, 6, 20, 0]
  - [58, 0.33680857700473216, 0.003988193838457802, 0.03388849833068985, 0, 5826, 5, 6, 20, 0]
  - [59, 1.7428296068481686, 0.02296698935922755, 0.1759844914916339, 0, 5966, 3, 6, 20, 0]
  - [60, 0.9613638805094062, 0.015770646893565075, 0.11266873867456569, 0, 6054, 3, 6, 20, 0]
  - [61, 3.897680032926961, 0.04479256447791086, 0.38924102059172594, 0, 6176, 5, 6, 20, 0]
  - [62, 0.002335979871586195, 3.396104794183258e-05, 0.00024923040690193345, 0, 6222, 5, 6, 20, 0]
  - [63, 2.7138704192588285, 0.07004037480393645, 0.37604707024583156, 0, 6326, 6, 6, 20, 0]
  - [64, 1.4325766647531517, 0.024521710851251495, 0.1692672790986238, 0, 6437, 2, 6, 20, 0]
  - [65, 1.879016230625392, 0.02552775132125251, 0.19719403539167146, 0, 6528, 4, 6, 20, 0]
  - [66, 0.7516064922624239, 0.008734225261872538, 0.07562177262722904, 0, 6653, 5, 6, 20, 0]
  - [67, 0.005124580042385126, 6.860943379657105e-05, 0.0005178405178858279, 0, 6797, 3, 6, 20, 0]
  - [68, 0.27004025893103367, 0.003697571276781134, 0.027820161272641912, 0, 6893, 4, 6, 20, 0]
  - [69, 5.122773215041668, 0.05801435935433664, 0.513380837907271, 0, 6984, 4, 6, 20, 0]
  - [70, 2.16706133363075, 0.04512078872702154, 0.28934037567305065, 0, 7009, 3, 6, 20, 0]
  - [71, 1.773849954373506, 0.018880530644058695, 0.17655629342420334, 0, 7130, 4, 6, 20, 0]
  - [72, 0.01636098779182396, 0.00029769496624311843, 0.0018529632125925584, 0, 7293, 4, 6, 20, 0]
  - [73, 0.5273320315119966, 0.00848011531704347, 0.06075605147381897, 0, 7365, 3, 6, 20, 0]
  - [74, 0.0010760489974952743, 1.09776602141483e-05, 0.00010706390625047217, 0, 7429, 3, 6, 20, 0]
  - [75, 2.499440167220888, 0.029715455541342996, 0.25108859807266404, 0, 7575, 5, 6, 20, 0]
  - [76, 3.1835674740129933, 0.04691017662728145, 0.3459862918113158, 0, 7647, 5, 6, 20, 0]
  - [77, 3.679949419977345, 0.03682380638710887, 0.3661479567376678, 0, 7725, 5, 6, 20, 0]
  - [78, 1.98624654419647, 0.019955292880489167, 0.1976211889638223, 0, 7844, 4, 6, 20, 0]
  - [79, 1.6154825101687607, 0.016754590250781302, 0.16078723613136037, 0, 7935, 6, 6, 20, 0]
  - [80, 0.4945549352603485, 0.009956703608924306, 0.06755837881076067, 0, 8055, 4, 6, 20, 0]
  - [81, 0.3943658956390412, 0.006143371157356176, 0.04460039381220824, 0, 8105, 6, 6, 20, 0]
  - [82, 0.06906340620692027, 0.0008421025588853789, 0.006919337848083576, 0, 8294, 5, 6, 20, 0]
  - [83, 0.006395691396775649, 9.174992265993616e-05, 0.0006596793804942855, 0, 8336, 5, 6, 20, 0]
  - [84, 0.23661953738342478, 0.0024022773160721645, 0.023541247657132384, 0, 8493, 6, 6, 20, 0]
  - [85, 1.3940924919730044, 0.01809477503021172, 0.14375925448540752, 0, 8559, 3, 6, 20, 0]
  - [86, 1.9321384204037746, 0.019322866327718992, 0.19224519671190501, 0, 8618, 4, 6, 20, 0]
  - [87, 1.5543305240722947, 0.015596900776717292, 0.15464895390936165, 0, 8769, 4, 6, 20, 0]
  - [88, 0.19116579054693927, 0.0026813292994944506, 0.019748872632589804, 0, 8853, 5, 6, 20, 0]
  - [89, 0.11978745366896634, 0.001231470327020972, 0.011917060158995865, 0, 8956, 4, 6, 20, 0]
  - [90, 9.247710717079302, 0.1097874818914103, 0.9275485470394816, 0, 9007, 4, 6, 20, 0]
  - [91, 1.1040583734649183, 0.012617871269614, 0.11012731932751509, 0, 9110, 4, 6, 20, 0]
  - [92, 0.6121632079308292, 0.006170479225701673, 0.06090649647044839, 0, 9268, 5, 6, 20, 0]
  - [93, 0.004689306124523146, 5.761324781182739e-05, 0.000471939089943246, 0, 9340, 7, 6, 20, 0]
  - [94, 0.023971354666480968, 0.0002794134302835894, 0.0023956191407352883, 0, 9487, 3, 6, 20, 0]
  - [95, 0.11630553143102491, 0.002061037185688636, 0.012908383412522493, 0, 9503, 4, 6, 20, 0]
  - [96, 0.8265961680777635, 0.008882234272041427, 0.08240819764107779, 0, 9660, 5, 6, 20, 0]
  - [97, 2.9118611604726463, 0.03465114178222851, 0.2943187779618828, 0, 9768, 6, 6, 20, 0]
  - [98, 2.3584142901450873, 0.048670384973150106, 0.3104093272563791, 0, 9871, 5, 6, 20, 0]
  - [99, 0.6629291011485307, 0.008775592730053756, 0.06748976407283253, 0, 9984, 4, 6, 20, 0]
# checksum fnv1a64 1a8341eebaf9d34f
