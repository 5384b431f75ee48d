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

rng: 17030330554279393854 8823347908871817414 8106599880022486772 9144785778067089160 11167010262250188519 9361566993993663793 15529855463364421705 8779760655343386624 9660646730266033470 5180577361417133984 13070624596891283731 4849369453936959262 11357697949969810490 16204622663988768245 919343807429473887 5514318278753815005 8346033669150880105 7614486656235796652 13773149954012815677 13200724131744695930 2973412233375521056 2686722509753079577 7434989173931303073 13961339008288474199 5900304719056777376 15668308933327572721 14165046227996443879 5237658711945572289 13058155772363761506 8913983115786170374 9449802102699008239 15343844916196816964 16455005138080057512 4761101289102261677 17497548842483315445 13016477764341859766 7628948503110972440 1032287834730844031 16481320420395832736 501467614035297304 1314455701234701131 614773287263050674 3896715576815168779 12340775120943126744 8134472362708661279 15495394662663316647 16117107873788343655 14317810286514349335 8405267144705880354 14940661384464959199 8085401108837903592 13740154284935712050 1211341264439282480 7188597307986317199 13415913525172991780 3023860567129715579 2341925672519572481 2561213188138032106 2704911349768547279 1119815600010540514 432017510127007318 413689698835512577 11060008724312261318 1502462049975064506 11310257268644120670 8215262091798625274 7922754488327489024 3941044205945030935 4776315280146649536 2508407833400493924 6353670536720265800 8549187219196111568 16322715756089645300 9978415598184872680 13823599913225888179 12781379026080135618 7739816276443739730 16751961659981591305 6280796688835849019 12722490103176638718 921145650500734007 8117662299269457325 12244804102187213775 8581247359646874837 9123794070130817238 3114796488921044979 17698054761271891959 9871565008723083497 12237904629931606500 4840653477118284471 10438464115847391462 2789427995402726361 9411621258047872483 13922036914182732303 15815223614449209530 2813500939041233793 4706644923618653329 9155791856992594547 1809119106600514330 5773591543371109572 6631631659204665617 15875355157244971616 17772151741758268202 3103955873149908755 14603348470715921926 15311641349084033189 14676017087317564360 2522180876627161402 5908989222088405700 6638679002360494303 1532706378333658842 8061209335835510795 17646641589625123078 12112764033730467906 925372153778865231 8668920066485330532 15519087881347544082 6218873829804392303 14122562627046134318 9324189763523678655 7565820069195026499 5403713519902773966 5590942616420425312 13198449016152465074 16372933833798070648 14491339010329369365 14887509388694920527 8412637018851547803 4145084672926867317 10208019653057661692 13135359180603485617 16939503517272642358 16855906070910779146 13407342314266906917 6872255899663551257 13355077788470996423 3906200641970518069 2093553551874056217 8361987075237486277 4648321429503201911 4123755345693342162 682565527234004082 6491069830272580503 4137279297491696236 7297412938944689270 5290218993712691586 6449859910101143519 15293114422036585549 17721644556003266786 3991494187416359175 13570063303805071481 631902146692572836 3032041857648916159 14399058878539003323 7007260266401400430 15061590129138028783 15416344801832277781 14068111071460422629 9876255761100314363 12657282967064086568 7476802382343826849 16475573135573630250 1799237710178801418 14247355120308521460 27689867741172067 14129373593819739728 17644910241954242805 3864609402943368587 9438088489368047078 10439324585917462203 5467637935736259880 17302773648250377252 9014290679434588612 9449851624400233740 14831451975476778738 6942126468185987684 5682385437084359086 17677787880697485463 15812268249087721310 17591852188494460947 2865184451256792959 5805003202391368020 1654183119644827611 6573081230636562660 12806598836050228920 7294094707908539802 6062473106783578110 6900421618213795241 9602577980582095458 4799408619972332949 9606852707930789520 2351685288108532012 7451024523124309138 13238873391033332240 12170385504747780263 10757291821188187610 2174249443344236485 12546936434223159543 819180040527209255 4646662699656875543 315002836651107638 4679481354372849042 5905227989494942316 13076552313998623345 5325262001853708738 12713834017342017309 18347300416591574527 5734946209007759956 14599401625158832493 15122500255996804042 5848283709485779487 4441402582723247942 10820312780928666972 12374876111957341221 14542020278107117956 1108132758727312319 7623435693846122021 2266408945104151036 4036189175839769211 18249114656053131327 8690027561385555573 6994546480735645318 2436574770304310123 15266351035372636948 4810879431939599468 18067472103739026962 11568439191015920570 16844767694243399100 6445701039025701213 15763493935860689410 8952513301542513473 3570599944712171547 2017643639445948232 1613757114456170160 2599418152315920046 8097229360658007607 16600986746100867798 5488751312908381677 13496799579540893873 9537005153654583738 1114944225676798748 6568606004287959141 2647081178037149593 6483150950267059299 14084262028415954829 5529738994123056966 11283039238733144368 7366281223266599321 8333977952335859829 14700966602394718327 10802198943195561995 13575119596379622292 13328960830711459374 6355069727811114623 2087754160509896282 15992233404126312859 1684161370358503092 18128254938448381280 15790680688574006398 14454132193023252462 4574134388824764297 9967398642085480015 7767929587256745151 17832484326423402942 2514068127372991523 3662291445955495017 13781359848180451704 2356368079372953628 11925999756052886805 8925972035530273087 17442175090794387681 986187050873700503 13541152332384719916 3858606331521162695 16494865922553335775 16705803542859476981 10510291552986842450 3452734451294328845 6944652797938393590 1801349152178076498 12194239884197167141 1586316844216563334 690307410792480761 11870343183733427639 3031198417456128587 8145317548672645775 17386772443174857034 784693723947052726 10951449353441008207 10746984852538157668 3810608532069974341 9412645867158070073 3624033177761727837 6125196998629375224 15556257543522322282 7803376679623378740 4776909766196962592 13260764450917788865 116318740827415820 657284693336203246 1448934410894828687 10347711349567097065 3621862172217036465 1115963299345251449 6746725036554042677 9330004429846229111 4015079268619314658 16697464851317675439 11424837342604619286 11520202098184906339 10821645627101099107 9468833668705005040 208
next_genome_id: 10100
next_species_id: 194
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 8, 21], [10, 7, 23], [11, 5, 25], [12, 6, 27]]
  splits: [[0, 5, 11], [3, 6, 12], [3, 8, 9], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06752554683135031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3102426223016046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41422041479608973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8682613847563019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.988719348787299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799448366173472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11116339304295514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06665601877881508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.441221762105297, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7788335302616639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4289384397361127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4680374138693451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8257587664817527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7652173607977875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3977113460845991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2353711432816743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6133785321530385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06715331245412792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08782481054214963, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5078832183484754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1143022014652866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24148424462483903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37552481217237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11947972266768397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5628714585775543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5227605506202382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7975045352788603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.203647193780705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5082252969224543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4255792556860042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.308734714597474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2720615318266449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9702468948031088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17353042559268284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5316329336458022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4488466282896688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28079842434790625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9986884375533086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5898905045857381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.141291276351167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9227422915941907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2856442840580069, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14130826710002153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.163793625346282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16307235767616707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.223861075933847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7555261647260498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6727170756703353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8488503624811201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9451180425535219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7069142170396665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24314834957848042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.621322224324109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8041121729445755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2506013518332057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8662552059385333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39900663995683383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8471533507758519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.47591142426800265, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6411949821577112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8347711113633995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3282125849032953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24314834957848042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22010029827736227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09006970455379487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4680374138693451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7330621682597742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39900663995683383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18457806942932337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08782481054214963, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006479523656003128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6294177817822078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3716356977715294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3977113460845991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1616169808066206, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11878641753772834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9535934285437581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1561581195421855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7147188975230303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.453154036742337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37638419585146093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0545339494230737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9312012116558721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3861446804816313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2553275128217407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.048263521459022796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3394070171042304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02370414967257195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23669128740842493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1935960706866515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.266137965767473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9848124983737785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7210470315354426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472678336401046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23563084210451568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142962313461905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2423151034616874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7679806676294372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4552768365843265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.621322224324109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5158060371827504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5477608828731472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006910071939448398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04374898067678254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33481273870971323, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.173855796415384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5257198970504683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19741080348919715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45759121898442867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.303109361185402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4213946015278824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9494367532908226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9414858755845192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6627368299293889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799448366173472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3018731177963406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.048263521459022796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33481273870971323, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5754075738976319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43551001290182434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3282125849032953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6871233601053206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7069187208459153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15230918622713063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0261731348395427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3013014516053907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.619301962080419, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8544191165470002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18457806942932337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7069741438560482, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5316329336458022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9116321728907077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.436855952715279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7646931915118219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5979761592818664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3722992969213677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7210614354783413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.989180623655942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8451419027641827, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6330576163167794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23253137245673963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8128086550841633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.002752221168998481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.819639308634885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6493115516423829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.297839560178679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47762390397650567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44633103869549906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1169408290149416, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.529419019219885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31969858795493733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10638847151924924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1878771704240143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7976894948766744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3977113460845991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9442591311254792, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29375209930953816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0643890714534354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6634851832185528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.266137965767473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1424437209681098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1078416163717577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0937223520835303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0011365642935768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142962313461905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8684993521217237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5477608828731472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1988759420375408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04283596484492014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1169408290149416, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3864732938130664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17203412268035873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35646067478541493, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2856442840580069, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7271312916851553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3340293917352863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.248006562088685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.877430533211706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3152867129917373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1663783593334591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3544376751715641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31738608123464707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2546804825339715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7682126750754523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26856557379473034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6012499536484484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4692117019798193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23669128740842493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0643890714534354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5299828094205622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5935816083386329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.324271041521983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26350471107025475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2856442840580069, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31969858795493733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42085811956722785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7976894948766744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28371436931811056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9050515337606164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8895697421310027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22223262852453896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6034825025776098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1727248055992484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42939193657756314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9119296343114649, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30178999212021945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9832471091836825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1514668747396071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6914788656358896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8860836841963069, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34311396528344373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15541647813079318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2539656234845586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7380606813796075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9520647162456859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435382692883688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.297839560178679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8538147289257034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4131152551673859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6624388808297215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9195411003455445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3432592437344706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37379573082438633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9426728425499318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104932477315463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.941773617950962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8248992395897015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1905594584960109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40320796142242665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.469906044844778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7747229816480111, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.205010184766741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6281571396545689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.645851890473687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6902703015306991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2506013518332057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.651417702295563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8471533507758519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9853790416530361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08782481054214963, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.163793625346282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31969858795493733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3192947257898306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.819903811808705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7555261647260498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15363358998575674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3468028315514579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9442591311254792, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06618488326647087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3605912700899557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6555218094212933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1623765069607011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05523900360956385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38216767250944295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1484259659582041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26856557379473034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.06943928145593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9085286558405301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3133951273169748, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8838564254179919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.124289519828031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5771393365187929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9595207720922156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6140931341779692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11805541347116821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3349624605187016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8232134700204756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799448366173472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3018731177963406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.74456103684552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08348041630326264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9458309163331127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13674906454987448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7976894948766744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7056390079126951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.203647193780705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42527600238691954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.308734714597474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0270961882521563, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6172848053420861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104932477315463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6502855283598439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9800463317422903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.278099680786109, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3650465484383643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15198973014568695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34190628566501946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29463833588387006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0903556279540921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29375209930953816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5510978119914198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0797165474302797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4086048723341558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22542640651660598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3373523355090653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1078416163717577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08408278021864315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6217110990826564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14130826710002153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0643890714534354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4705935809716613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.266137965767473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9435766057401145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1424437209681098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.284978441677165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5829568204655544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10383466682136205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6061682896965941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013129962907450332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0401681039054373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2353341198911307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12956728951430213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.069143684346862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5831961819698157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2080795075011341, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1798824310383793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8552150234855053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.532903142345694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9454386677231273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8035518116001978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1169408290149416, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.257150541459782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3988892584757502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6151445228887213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.295600103501931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8504973786103363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3290547430892443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3462136227779954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0331139008699473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3589359624329522, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8462061792004226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23669128740842493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8390229524191737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5157912730081893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39944033448760025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104932477315463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.266137965767473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3650465484383643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42740496526601823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2440919536083503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47830003924845055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142962313461905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5752933145664069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.883976282438179, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18590183219773398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3977113460845991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1977077648178297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6854141544199758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9442591311254792, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142962313461905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12553097832910667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1467727163966783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8504973786103363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3030468650307267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3290547430892443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3462136227779954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4966701747014674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.205010184766741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43653329321390405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20318252609134282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5060888019933575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5722542868005008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6721589673786419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5316329336458022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4488466282896688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11619334200893183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6018911394917565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0003098649010638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3827010597331939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7594261036534624, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8507282531939409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1177286783276501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29375209930953816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.487390280430599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3326529150434524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1078416163717577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08408278021864315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6217110990826564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9188320595668815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23550061540996248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24314834957848042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05845029844365435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4680374138693451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.394001499238972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23595418172264399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.461206420302147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662613962219024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.851903896687795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8544191165470002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18457806942932337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8276844881333058, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4692117019798193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0874717961315064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.130407059053103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8544191165470002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18457806942932337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07829335338521248, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44561367410223657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09041871472651611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38359052751262857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3544376751715641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5158060371827504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9494367532908226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2061861097475752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5467487815083067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19260668710422113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26856557379473034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.06943928145593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33481273870971323, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.257150541459782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.065441322821182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11692299122243742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4426361856905066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9509014995719405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8504973786103363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5873943110852893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7729719357106808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09695415898985682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22992854044882932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1571110894016313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5077973835712235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597036511873472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33266519985593257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7917382690089942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03714268245919217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.795062341872744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2049339306368541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2387808352800448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01551761782785488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6327445907745742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5158060371827504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.778636846744259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6627368299293889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005810493259402527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12420520889782183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4748490549437856, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29463833588387006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47970339636830206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6258408210537675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0092921395651149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32072896836217696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902901879197636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8403591807045512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32132294597074273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6217110990826564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2225512630127423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7850977242151933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8682613847563019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11805541347116821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4003007193682109, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9715053695286826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7612394941616019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.048263521459022796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.061739212853491, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8542914143700926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09030166807260023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08348041630326264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5581809120071964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6709413961936342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5227605506202382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.975757169272286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.308734714597474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3145193969409956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19741080348919715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47049370487365927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7302225561858839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6257878607306047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6184824957483457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06109006748557139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006910071939448398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33481273870971323, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4692117019798193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2610610476526136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3819517685664999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4594341255630177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6511076427772203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010093852415993365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11531807528856704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0984766324634388, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44859625635727396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31969858795493733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7077632307638062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7976894948766744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3977113460845991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9442591311254792, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7060442709180381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45920100015578713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2584729384216003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6956487173095094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.819639308634885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3776315585603272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12901447534443572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08701781125556654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4272417987866386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0261731348395427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.297839560178679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8538147289257034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025839605294097012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35744373978110955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2425778410399573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07605800495511039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6297348682482604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5945098859735345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.833695553068003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.275208106977717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3297661447190617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5665473998711759, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.494733817533554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5158436651490935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.783048017524011, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3928773432462403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07329595914281206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1614618902235005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.701714799769052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8299316259007379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5779956136152382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5085416284132913, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9737810116279538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24314834957848042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7518633623330334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33189490335772087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19615231736750133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8744579945750877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6645989805835276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39900663995683383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0243315127961705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8471533507758519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9853790416530361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3313928401513081, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06860643094688468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3710539691799406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7603834703255297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.621322224324109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5970710702516913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0261731348395427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5544769434453651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6627368299293889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006910071939448398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1561581444374428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7928685038312602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5542315211853059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19324847570622816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6258408210537675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35981055767179937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6259354289979959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4219728571348575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15371878400286965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4271541142982419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41340325032822384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18457806942932337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6624388808297215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1780120762937034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104932477315463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.065441322821182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3650465484383643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3290547430892443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7927173602815049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5104797269819862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5842086725933853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09499351339027462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08891281793768913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7976894948766744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5477608828731472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9454386677231273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4301556038251513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9442591311254792, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.163793625346282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5974102557500673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1035025642422918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7202425864425357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597036511873472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9864624099730871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8584512970058293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6220997519541639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0639858929762841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07840682840020924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0021811513931894178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47830003924845055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2603141687104076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42170533929370263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3372714672505671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18447825138752988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38216767250944295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2061861097475752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.205010184766741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24987609366777197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.266137965767473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3500285202465423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47830003924845055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0138634229662205, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14130826710002153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.163793625346282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8098649532933635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03689427949197244, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13262175761845435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.163793625346282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21052241161868812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.309009154794881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1401665802555232, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7555261647260498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5078832183484754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7060442709180381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3840744313602953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8947785962079314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006431823126272024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47626310554106865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5227605506202382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8111596979530553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6856765560722857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4255792556860042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4657071026483124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5590770554873925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7594618624385165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29463833588387006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29375209930953816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5510978119914198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6634851832185528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.034448248987459, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7884365026133402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0866328413830182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1078416163717577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07025204547737063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6217110990826564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8548016397686302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3340293917352863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.19437216849794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9652701423630426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3544376751715641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.953480759979353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6259257687593535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2061861097475752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.810729823730263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28425656500298097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.06943928145593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3133951273169748, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9655237071441981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5196839374341352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34396611888449097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8583896708206504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16485855769913194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.846134373452089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5060888019933575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7264663553087887, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37151968524783874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.259285838025405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37166792295166234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3511906171291556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04770381891752021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6705118348459599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25813682501033364, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27069683758079266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6388888606560048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9222821563993132, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7060442709180381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19324847570622816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4439301135554348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.304409502991523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902901879197636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35520421014849834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07527574934073816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3536534224282778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08510894619623666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.998656320044129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13070655802840792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5078832183484754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1143022014652866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7866204601196456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.666346864158966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5227605506202382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7975045352788603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.203647193780705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8928827686607219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.308734714597474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19476768456516858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14130826710002153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4692117019798193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7148217224267679, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597036511873472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.441227865498528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07169104855524527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9855030115476067, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.851155327627402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15993788233825956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.638655544454281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7122848095274741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6639801143504123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27069683758079266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8791123566798655, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06860643094688468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08692626009669235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9541422752759469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3364847132274496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00049789448784128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5792686899484858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9025793364554484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5158060371827504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36133955667514717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6330270200975325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8504973786103363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6238690373012786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3462136227779954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.731157788126727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33481273870971323, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3256267355107426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07102376495191634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104932477315463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.065441322821182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4058293033634643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.541785852533451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6296943638125905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3544376751715641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38216767250944295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9454386677231273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1216189747062726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7499378362435862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3133951273169748, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39521943252131764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4129872600624669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3289180405407426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1353722929955064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5434441629307094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.594082953518062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902901879197636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.823154810408825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.065484726892089, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0261731348395427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5340534856424173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9878531395589085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0213727615784833, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.205010184766741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.631888793467578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5008841337599501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3432861823462696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9855166792852764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10513978384798395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8716076813586981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1776203788944881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29375209930953816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5510978119914198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24314834957848042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056513442805268564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2644114536022897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3661051794837119, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4508521313034934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1078416163717577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30865102420693924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7761053904248147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8471533507758519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0029583416049812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8810952135425731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016910737280521504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09594794745397472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9383702878905018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8504973786103363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3290547430892443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3462136227779954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.731157788126727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.64078869029915, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7060442709180381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19324847570622816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6258408210537675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.53680722664984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.579354804692115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24127400191843484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3158621162024735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6724363471781394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5324639776350109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8915214852038535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5628712986345928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.630148217822515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5477608828731472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9454386677231273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8443102727421143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7173411931859925, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2606131933174366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1930351018884813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6894854517979265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10088102218724462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1266104893688369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7634616570333321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9494367532908226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.988719348787299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799448366173472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006910071939448398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42623213882514377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29463833588387006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16461072708334243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5785498874587609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4816117178365176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6491903197630629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2953512737337591, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7008896796119223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762437776699578, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7314440139739141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1803047338757489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3544376751715641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4152119320791394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38216767250944295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2061861097475752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2025311130710703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.06943928145593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3133951273169748, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3814807657058402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3282125849032953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1468390415784118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9463374660748691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4885782843235592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0874717961315064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3320049616093217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3543259806199476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4692117019798193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06752554683135031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9535934285437581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8081208659161097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41422041479608973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.762820104235824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1008183158146367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1846888364803412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.988719348787299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799448366173472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2875726498588729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.020819214798746682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10946925115635919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5316329336458022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4488466282896688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1622169985404538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36965013362877996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9454386677231273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016965080855480437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8191444610803968, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.257150541459782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.121881432191271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056638857283667826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9224487956379497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4953321461270599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.304591711210585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9044162937966141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3290547430892443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3462136227779954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6452633555827268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07069913833770186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23669128740842493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0643890714534354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5859170595132677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9768923329328327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1424437209681098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2846068243338402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6392039879758673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.795062341872744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47830003924845055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0067829809789028, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07705143043505702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7060442709180381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6258408210537675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.172796394843297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5732072589685822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4680374138693451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49264301314863557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20267250114594637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0643921022385898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4827154033617648, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.623731492720607, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2702432522257453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.70856328841443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05024890178977337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597036511873472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9057926444071083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1280382885887268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5124249080785033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2909585967513568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7555261647260498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8387465347081982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5818233442079689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4131152551673859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2311137810084008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3363282522134612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3712078459600152, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5078832183484754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7272532560544228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8656222973459213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0643890714534354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4000785348633924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7975045352788603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4180219553326401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.476726243554479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9302724244896583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4255792556860042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.387238804425596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02831717355358604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25858803770436634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7471626475971817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6299210820130825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2720005769879028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5316329336458022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3884395473685323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22407838140074465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32309067957599624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6445349591408767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.781891494202489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3650465484383643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46655397724434244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21096880012236208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8973802226451475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.149557025689084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4405059701263097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0327430376893558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5777607438534118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3612127758656887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1077919814509527, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3313928401513081, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19101016694652648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4336141896068872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5895803740456198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43653329321390405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27638436591554466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597036511873472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7831569847098943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25879339958816483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4127435002016224, enabled: true}
species:
  - id: 6
    best_fitness: 1.8537729687345692
    last_improved: 91
    created: 1
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.08569405634088456, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3955154658767497, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6144769430799458, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.9759645421663636, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.19700096045578486, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4244701302576055, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6247658338663578, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.20722348364535667, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4009611546420428, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.07242005261352469, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2958755361361842, enabled: true}
  - id: 193
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10080]
    representative:
      id: 10080
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.39521943252131764, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4129872600624669, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3289180405407426, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1353722929955064, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.5434441629307094, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.594082953518062, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8902901879197636, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.823154810408825, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.065484726892089, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.0261731348395427, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5340534856424173, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9878531395589085, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.0213727615784833, enabled: true}
champion:
  fitness: 1.8537729687345692
  generation: 91
  genome:
    id: 9194
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
history:
  - [0, 1.2118207835368282e-189, 1.2118207835368848e-191, 0, 0, 67, 5, 6, 20, 0]
  - [1, 1.2118207835368282e-189, 1.2118207835368848e-191, 0, 0, 120, 6, 6, 20, 0]
  - [2, 1.2118207835368282e-189, 1.2118207835368282e-191, 0, 0, 200, 8, 6, 20, 0]
  - [3, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123511e-58, 0, 319, 7, 6, 20, 0]
  - [4, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123518e-58, 0, 400, 8, 6, 20, 0]
  - [5, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123518e-58, 0, 500, 8, 6, 20, 0]
  - [6, 7.620286816054551e-57, 7.620286816054552e-59, 7.5820896491235e-58, 0, 652, 11, 6, 20, 0]
  - [7, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123514e-58, 0, 710, 9, 6, 20, 0]
  - [8, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123514e-58, 0, 812, 11, 6, 20, 0]
  - [9, 1.7652901818808454e-33, 1.7652901818808455e-35, 1.7564415538191082e-34, 0, 909, 8, 6, 20, 0]
  - [10, 9.594885407571422e-31, 9.612538309390231e-33, 9.546629179028323e-32, 0, 1047, 9, 6, 20, 0]
  - [11, 9.594885407571422e-31, 9.630191211209039e-33, 9.546467587891734e-32, 0, 1123, 8, 6, 20, 0]
  - [12, 6.477016251717602e-18, 6.477016251718563e-20, 6.444549800394408e-19, 0, 1238, 9, 6, 20, 0]
  - [13, 6.477016251717602e-18, 6.477016251717614e-20, 6.444549800394422e-19, 0, 1322, 9, 6, 20, 0]
  - [14, 6.477016251717602e-18, 6.477017855528214e-20, 6.444549784275723e-19, 0, 1422, 9, 6, 20, 0]
  - [15, 6.477016251717602e-18, 6.477017855528214e-20, 6.444549784275723e-19, 0, 1522, 10, 6, 20, 0]
  - [16, 6.477016251717602e-18, 6.47701785552821e-20, 6.444549784275723e-19, 0, 1620, 9, 6, 20.01, 0.01]
  - [17, 6.477016251717602e-18, 6.477017870538101e-20, 6.444549784124856e-19, 0, 1722, 9, 6, 20, 0]
  - [18, 2.6712772556580402e-08, 2.671277256455794e-10, 2.6578873104003794e-09, 0, 1813, 9, 6, 20.01, 0.01]
  - [19, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 1900, 2, 6, 20, 0]
  - [20, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2000, 1, 6, 20.01, 0.01]
  - [21, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2100, 3, 6, 20, 0]
  - [22, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2200, 2, 6, 20, 0]
  - [23, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2300, 3, 6, 20, 0]
  - [24, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2400, 9, 6, 20, 0]
  - [25, 2.6712772556580402e-08, 2.673476363896044e-10, 2.657866109116454e-09, 0, 2500, 4, 6, 20, 0]
  - [26, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2600, 7, 6, 20, 0]
  - [27, 2.6712772556580402e-08, 2.6714262151427235e-10, 2.657885817441258e-09, 0, 2700, 6, 6, 20, 0]
  - [28, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2800, 10, 6, 20, 0]
  - [29, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2900, 5, 6, 20, 0]
  - [30, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 3000, 7, 6, 20, 0]
  - [31, 2.6712772556580402e-08, 2.67127729715895e-10, 2.657887309991298e-09, 0, 3100, 4, 6, 20, 0]
  - [32, 2.6712772556580402e-08, 5.342554511316081e-10, 3.739788157921261e-09, 0, 3200, 1, 6, 20, 0]
  - [33, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 3300, 4, 6, 20, 0]
  - [34, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3400, 6, 6, 20.01, 0.01]
  - [35, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3500, 5, 6, 20.02, 0.05]
  - [36, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3600, 7, 6, 20.1, 0.1]
  - [37, 2.6712772556580402e-08, 2.967236699922412e-10, 2.6629820195763406e-09, 0, 3700, 6, 6, 19.98, 0.02]
  - [38, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3800, 6, 6, 19.88, 0]
  - [39, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 3900, 5, 6, 20, 0]
  - [40, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4000, 5, 6, 20, 0]
  - [41, 2.6712772556580402e-08, 2.671277258356826e-10, 2.657887310381273e-09, 0, 4100, 4, 6, 20, 0]
  - [42, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4200, 3, 6, 20, 0]
  - [43, 2.6712772556580402e-08, 2.6712772589890196e-10, 2.6578873103749275e-09, 0, 4300, 6, 6, 20, 0]
  - [44, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4400, 9, 6, 20, 0]
  - [45, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4500, 1, 6, 20, 0]
  - [46, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4600, 3, 6, 20, 0]
  - [47, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4700, 6, 6, 20.01, 0.01]
  - [48, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4800, 6, 6, 20, 0]
  - [49, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4900, 6, 6, 20, 0]
  - [50, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5000, 4, 6, 20, 0]
  - [51, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5100, 7, 6, 20, 0]
  - [52, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5200, 6, 6, 20, 0]
  - [53, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5300, 8, 6, 20, 0]
  - [54, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5400, 9, 6, 20, 0]
  - [55, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5500, 4, 6, 20, 0]
  - [56, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5600, 4, 6, 20.01, 0.01]
  - [57, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5700, 5, 6, 20, 0]
  - [58, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5800, 5, 6, 20, 0]
  - [59, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5900, 5, 6, 20, 0]
  - [60, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6000, 6, 6, 20, 0]
  - [61, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6100, 5, 6, 20, 0]
  - [62, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6200, 3, 6, 20, 0]
  - [63, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6300, 7, 6, 20, 0]
  - [64, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6400, 8, 6, 20, 0]
  - [65, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6500, 9, 6, 20, 0]
  - [66, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6600, 7, 6, 20, 0]
  - [67, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6700, 3, 6, 20, 0]
  - [68, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6800, 4, 6, 20, 0]
  - [69, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6900, 5, 6, 20, 0]
  - [70, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7000, 10, 6, 20, 0]
  - [71, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7100, 7, 6, 20, 0]
  - [72, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7200, 10, 6, 20, 0]
  - [73, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7300, 10, 6, 20, 0]
  - [74, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7400, 6, 6, 20, 0]
  - [75, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7500, 7, 6, 20, 0]
  - [76, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7600, 4, 6, 20, 0]
  - [77, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7700, 9, 6, 20, 0]
  - [78, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7800, 4, 6, 20, 0]
  - [79, 2.6712772556580402e-08, 5.342554511316081e-10, 3.739788157921261e-09, 0, 7900, 6, 6, 20, 0]
  - [80, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8000, 6, 6, 20, 0]
  - [81, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8100, 7, 6, 20, 0]
  - [82, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8200, 7, 6, 20, 0]
  - [83, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8300, 2, 6, 20, 0]
  - [84, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8400, 3, 6, 20, 0]
  - [85, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8500, 10, 6, 20, 0]
  - [86, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8600, 10, 6, 20, 0]
  - [87, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8700, 9, 6, 20, 0]
  - [88, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8800, 6, 6, 20, 0]
  - [89, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8900, 7, 6, 20, 0]
  - [90, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 9000, 3, 6, 20, 0]
  - [91, 1.8537729687345692, 0.01853772995447342, 0.1844480814870266, 0, 9194, 6, 6, 20, 0]
  - [92, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9200, 5, 6, 20, 0]
  - [93, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9300, 3, 6, 20, 0]
  - [94, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9400, 2, 6, 20, 0]
  - [95, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9500, 5, 6, 20, 0]
  - [96, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9600, 10, 6, 20, 0]
  - [97, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9700, 2, 6, 20, 0]
  - [98, 1.8537729687345692, 0.018537739241798176, 0.18444808055364037, 0, 9800, 2, 6, 20, 0]
  - [99, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9900, 1, 6, 20, 0]
# checksum fnv1a64 735662553a502e9c
