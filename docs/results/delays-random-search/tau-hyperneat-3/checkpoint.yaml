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

rng: 13677541591439054516 3594416901211385156 7388587697762412634 5186931246494689743 9947460433820302801 2816517243712227025 16797921912674055285 570203920270868534 10844921448535910234 1646687430710752955 8513242658233297583 16563810422518685234 13256630324565869918 17919192163175390809 12879510709359106947 6627194469909262001 16203757396320827671 6071092085177902347 14999076707380002625 8193909133422482604 10607980288322692445 15770275672845047433 16997218397329346021 603692317811400545 17376792068286095011 17638060067550058794 17020070678645712002 12045163408783472554 14957533935502275255 4591864040303592917 12295815712863680113 7795976436607351552 18072258157541170863 9159375828057356295 13882063323796464379 7787678429372349643 6774697380297713931 11867155163414013594 15287834051280781880 17156957452638759351 1705308626979526481 16374632305710202066 10908216694738894782 18391906676432611688 11876370460039576530 16048833787838013536 6993349875402206258 1631983293975962721 1099427452978318771 18358400311558165869 11230124545893354890 17531761207762208781 5455134851380503566 114173987054130405 17439400488673708646 14436235929241448580 18251263722270827780 14685427573715482370 3075690578236056255 2735905427475930136 15382093740833540669 11108951066321333509 4542060529296943701 1967193855740568393 3888004696084681857 6358652246200463760 9988853051381529002 3913542635310092213 11810285166271627792 14278647643328509044 9321205745323364930 13814942056662137988 12301567238292198495 6216149948465918660 17709716174824197988 15291245335350451472 16282939144880611910 4892010898433383030 4672737790670542009 16443248176768343052 6693575764679682088 3895190082620351796 10759225941344068101 17564709785271289953 11871777358470993667 2796872037510646776 15079505116868840019 1892440772881641172 10347942509464277026 10194333803594376711 4744868420591196954 10070235234346684586 10518519031571022674 790324159355823269 2614588316430954205 12341480528063107814 17409013763287422679 4409668664147906706 577891630419815285 15858684972131181802 909419053116640513 14202701394285814697 12513389298395588234 12509903969866093225 16558939368028393976 16049089574895504195 3476312535950317840 15045248749630332519 3175120220508394588 13510620124961579234 9047923717840536985 1899160438063205537 6389006307513137888 15833938335669773216 7837143688459325665 11527599463086893213 15931135634008379169 3696944157067245920 17010735268342786843 10572658632298639256 18128404033527540115 15010578044662104059 8602428904225864363 16381267292352180160 5028329735583750455 2689572203545453881 15933796388058032601 10695933667797968401 956430144207005305 5247236981669844227 5864477608182243723 8491941791871696720 11397384938744380874 14334866099340687651 2235123072654305588 16066207591743090574 2637454464739966453 5922981711511221729 9171980623787093760 17987318986071636593 9332034087402876757 11577763327037865215 1032642246527680515 18156468220636889850 8009051129601175783 11845231260594790176 13109024236128028889 3000262598455027711 3887235017229780518 6696685410951045989 18121052025323690950 13182201498041974131 9301206754856887688 8508579618400618983 1773226862671997793 6503612757392351224 5095925676184236493 7218745803691880415 17452293791724235869 1375448470601542066 15835582560024415029 2555403730734904399 7795164974059016396 1168608062607790224 18411996642223741721 695505735173099317 14874007540282093492 15474103992392958772 9165740695074175920 6540024786925585841 7317498697608849469 12544175242517427800 3473345093311175680 2497409316540979259 11785336189283150056 3728688195429877389 17816392351228357725 6084318777633108155 11134060379057902599 11157393844120528546 16880453129351920538 11010846512688843880 5611012602641551210 11283044048413104072 15622027066224281700 6369470184130315079 1455997182718410870 2011821209827189828 16889415769987242660 16108748967922761184 9572517489580118563 11713783266114972400 8108721899128706702 2405830720238972076 13026650918506199601 17869705386793001985 9801287310879927140 8586151280505146053 3239931090089114086 14832258639323953414 12653479289691167805 3082079114641008599 644285682418899139 6693622176184822526 15216229606362537307 9807405027484489459 1888826873775213524 15378352083460047701 5953523612157055051 2891717554660540712 14341497621483722634 4449350255505026540 15227147368496150156 159068780680420602 14348282358430969750 6963693890411193975 11579378115143798634 9884326530356703620 17730451419734825417 10401900819063986603 2019081061698784641 1998832345218195233 14271409333508496527 5942401312840144681 11246312327803399920 17336551969950796836 10783014072965945800 3016174758555014250 14738514212604491128 3178602095425255935 12573004401572689259 53566596642378195 6005889912918382835 6664408586966444557 18403162025421252603 16819178634210863781 463504495864768854 14440165196288504493 10802985822714286860 2281445415137524146 10603144419612741593 4358163086854482410 17449805231048060562 4290830985405329548 5812579977690822179 5768606852119721997 195079513146551323 10831490256850023846 2039842730988209546 5056354067058748921 3753820743412098183 13185750079081801893 7265983654001480188 12292181066851953389 5936013016212823463 1825083888618496657 17851199149495672876 11302219745761475836 11340896165998005769 12924242713608599170 12766846227090778015 11315284351031395591 16382398051544457301 3286443994030849151 17647620899729179290 15960654847221962585 17346138765319665878 3950512004366886405 18364703815150820953 1570370690460536347 11656611147034032190 8262553682460596213 12884314060372917154 7804314319975691508 13687322884718259176 12222671348334790647 6379871510367392708 14182546313010078927 1302418831106950323 11703142154383396716 3740566174136391667 4837843931797389136 12491853660696497121 17784488276425394376 15871782808779368364 10846549210159485982 7155418538682256860 5319826752320110018 12265133228990489637 12062772422850039375 8696455224200371752 7685649359860866935 5559589255714803339 13143578246346218528 6906608679890724612 13549498650192523308 7766244740697009692 12120913655137998184 15428719169962572379 13608660720198322561 8105665646666073411 6673690704781850040 6781555595994849172 14349395620110602974 5246001950234132579 12955672126490930324 16661177483229631308 2176890595616740481 1568779061550747401 10950585508334080209 304442470723098442 7460370564977022114 245
next_genome_id: 10100
next_species_id: 75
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9012046221106527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5921167999104977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9882027117414023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29832231417965316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5654327754582777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3186003485780202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19103490437036075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03606194234064963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06506361736927935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8270524330914613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4486697724365536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3408764302364564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9513927391650421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5499513064478316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5870467614585517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7061173553659537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3780877010377228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6531033068848804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5670160385111944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6262302799736821, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7733942569557577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5043837686886363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5529015202216234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8412399721103208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4612483229120792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2839099184610503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9615022133482158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24766870497533944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6586548407012491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18972009071458995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8290595619898455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4572857596883575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7313109957688457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7992665125839857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6427716116722508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5161863482859994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24468356936978042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2668445048152377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9389139306136589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7082222061871823, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06368254652366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31913134014547495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5143349927629888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7268995620365706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43147870479383066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32349897662319793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5488121343970882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.52322592816174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9928159172112421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15987803610861095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8613724366130013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.009422801118582402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3946731990697896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.675604355766015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9613823125345005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.620423795196152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0063283632397694856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7075040708120832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26899890529960224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23174332645219464, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8231739960146296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7856569843436463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036658218496597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6752208024475534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08903954276464421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014569715838958608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8029842245708081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.54263155239285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.99438532260572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8225054321548178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02388063676420127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9526684958241931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2385337449307856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7356331426662954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.060169255818687484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5581550328723928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6879959034508478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6941589483931208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7285682243136491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.848159765515107, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5493162933002971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0799907312599566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08870193404414817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22069390311763137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9573425337971269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9638224202666721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10186039293249283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5611496981307709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4322186959300873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7327819221925633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8297803016542891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.890030197308495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6892337278149805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48454173154325075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26823438560649704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9239357814465099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6541285198305642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17647399127252128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7015577037790903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0798295166061469, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6316117815134668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685090391614206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7412899311025314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9651363218853706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7546830095590391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03369238429347887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5044794448930865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07279966654589365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9696486890932492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3687016844231734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3256185033618786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7687525789029372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6064862763261003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8842951446068288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.016820815745575368, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4302311338557512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5502638986073147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15480679790644336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06952688288402231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6822270117475273, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.35282114598879755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5459382418125382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30234703129444807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25831324324403715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5856017177257664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.849375552193026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8971450274384967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8082441569081031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6715837652326151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5407617152748856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2713714361954265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3070166506058072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24993764295520804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23579052063387884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.73987362421261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8461402075289413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5524426845088934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9080075080242853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9749039453295505, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.702855734820244, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5391155497442186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9590611221367515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.863260518617285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9533621180404821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9342263920070324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.539672877635889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08910564689664557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8633202256925963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5021067953272504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29099072106966317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5510047284041881, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05365667284713416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30370164600293337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4127201140162151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5388412286218514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.419728162056626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6461040145683412, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03677406210595513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5772593825443699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7477677411163788, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.09377605668027389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5437647705094344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08816759152889775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15628493440120583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.501851422368512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25727108610811333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7119255593781668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.007921824958820656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5610714810556496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10702082197895235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3034864841432505, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12863429314935404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8299233068155685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10340101396804813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7012063393666295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2835168197590101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2183881008728874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.020567411658048318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7100760643635267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4230622766599039, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.32404851713062155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9695532645124776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29166545624218854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13682592573964225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36463809134334735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6850879768497673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.517595561379488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.796890423300813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6061932425401935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15041592718584607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.651819592462447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29459074537605656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6559090197674602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33207891741361006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8433256150348767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7700270586513913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9058805505245149, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6357580514503469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21297026183173484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43282843723976705, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.615293950438536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6631607578341512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027972860437800895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6077391307094999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18318693354185367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9292883243688252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9413818205374398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4827174147315849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1985050461612401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47005196386734993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7289065206036058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5370994870275556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.514662126735052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9864656147647164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8560948443347216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22677306698746436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3496438443669563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4020867124060452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5460852107009042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6918995638013781, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7424195754635401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9581752569868618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20199458588278718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0013179997763586027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5916081447740951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06028441121528738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25457414589662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9582267937694884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3196176021704964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05189361966061323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9414602363718876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35548737462791635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13804083290519853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4847805140264865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6402679287293256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8917258459055875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3700857201676848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7315752388702372, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20539951877199192, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17270142550465417, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.636850870447468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6381517699149306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5117969673558393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5488941468137472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8293498862367721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6819200820887843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6688218815595022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6931292682084416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4310239946280674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5748675145630884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787975097870001, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2137450354235262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5439292714882451, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0612985742862886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5183033257267755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.912714813670316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8621938033078242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8116634948206931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46598796985889845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6784404874161503, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5911585977651981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5887993977676522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9691502509372363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4441585415948819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26067300908663493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38633052549135805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7492762652086946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7636973043132995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20304059368395033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5781400005516224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2956666514255961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6267594079202761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12145744265791159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1125246547842762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26975560004077037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6665928938830141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1037701456521194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1716745575450156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7859317930760996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8036107363216145, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.041111657589060435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02885602688608957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8879561505404003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617226913159131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.748010451605954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1638088111751057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11227097444892009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01022341505899349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5265645063389515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.424341971718321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5764834562759216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5386585077553212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5860704680619784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5243961774386945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7078528360924843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8121082082121027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.808762422807622, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9461749434855098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3508340872333158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7684870665505994, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2623703345489874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8375340310252892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6025040281795411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8136678868591827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35348048005605204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3682769417566709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.007212321362596308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9941129297651028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7120868882211708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09904471991603359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3827543527835089, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20872502844906826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35448121016668876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8727926495877478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22109597926609958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3251366530562223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.044964847876975744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1471899697698742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03315077816174172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17271829472864098, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.781512434459452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6678410901631422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5576082065161081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11139286284491035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0036707378182498918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.078803046839937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5370547902577449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20832772789065768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9619164220001966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0401677023318896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.026195358046238848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46804973847483566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.958252183375794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9846168916297018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9505917315861976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5515359136341025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8002561940831487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6049878426705642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31742813748308607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.038346416744760914, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3033759162212799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17416277710517547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7205181989036678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26879708225690346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6226362284615032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3442889456987823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3241046841939028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4206974440045643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08997137747535588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6962218175459953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8344133747779867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12643412921533215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8517355546272809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5771703916522499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.800123638990663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7633256079936519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1403081268218791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8174471264049896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4931457086923612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39113046786872085, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.49519494900229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3783138594194513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5349771098529024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8837561003980892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07131241145182265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6717605238587243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6512125762401868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003677250001462129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13713219239776242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6520143342855922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1826148594919037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06174415877153083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4515378290318006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31617581525314575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17717759872248573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3701506431444963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7754577136758607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9215032093123015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9613587930913805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6879842726189669, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7579372267864597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.292850226545877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10191792863787152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27528662012038563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12298643281871735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11496750157434499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47094534672608246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6953711074020232, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5187922583419564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6379427599447194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8601381626856395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2847233114105281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8673879641391542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05530366509665874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9825651464947931, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4764110540900264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22497580737049483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5000582843552288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8373289302026454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48610522784495447, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9428642967508685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8596462601715875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4674585944544196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9493759313540644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9572589020092748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9881584952974969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3323849374749155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18283927713797055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9368168874519778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23877839548051538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7636460832300982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8186775955495829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.505057709477398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8629222624668507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25369408846224895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18376009474485722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36984817032743567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23816960461682224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7193370286456109, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9353395941795888, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.1407688267490952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9879473181012932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7818048786392546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7956915158659796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7514458670126749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8412761555369619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6907078431155085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.714870481591505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5819026101073717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6688769252136413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40333137743097636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08090483463939413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6187754275406148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39240604495564946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5474758691751922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9483282323839735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5480967403408161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49098114727397335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0987464076091158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32350994766118824, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5800637690009545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2393213139238768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8239017942943991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4094003260260419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10784455168661711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5552835370932414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18608552704017733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4248847725959257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9122802708892717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8609899506872083, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8140020743803662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23738003778372252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3034931668682852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7212608621302814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5625937531326952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8012743954584456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5184197738024225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11853573311168475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8839733744077987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.883151264308786, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9530916312191684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7087775961030303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40888266069293455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2831625807914835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6926585451220368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44770726735960586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6092952751931793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6571260119409197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003034534154628954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2659069404844079, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6559646403839059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16463607113124423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0960441396311369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14038657734707005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2372736769983057, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6169710614088526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09844875494559502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995942658846503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5278722179413238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4398887917612837, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7257806515787444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23592821384155416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08860733976739033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5456758451403989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22496416948116926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9347858514279614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1548795837439343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013899550745646527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.686308664620751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5977762007020444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5296920148967406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19860038280307224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40436612405780403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019021803009199978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3366819822323184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3510394077903416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5010799377694752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7283514256318884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13315953389308421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04293754876561362, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.015225486244165864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.931507526344755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6897124516680222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42849536224980844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45522155363181493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7724189816717135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7424052423529424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15492764912299783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47820391697703624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35482689317902283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12817441172645583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5363939127471129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09150032978344158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5904658477861708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5682658696283531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9595158714595711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7375677564284726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467978357804588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8818632740507188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31003860564896457, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.913393624241692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9226519971848812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437163150029823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7868374481292655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8409634636072589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.371931533016568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9800722139897851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22289202220665705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8034501668693825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2811908770017182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7020741050323618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5074211101166421, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6277225626481984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49246489739764776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8975371718534262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7673002690565818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.874808130756346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5925698941450741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3448121957508363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.98488600872695, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7110234040526517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23496186390582774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2777447819418519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4854302541674056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8482783613133078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7250118266039387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.506484044042967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7409879358933391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45871421344621344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003499325185846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9882848093117242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9688252443398437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44633597116346246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37112019462193846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5615111449144219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3867701710470499, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8060038329155934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6989120075419528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47250735666091415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5135197509737548, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4174359865030586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7651798762674737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4388865707187186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7515687011411485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6949930302564267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6328709562368293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4852776659729088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8292304083510673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9231089698389838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.993674283946669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7579002663243612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9168138658385017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2521670695126563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9167939802296352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23143592676144542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29607140981726876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.029622417762548814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34872023245039907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46909898634324465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5047907164197287, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4222606542374985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9558961928180734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7176403232320354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7248702428206735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8882657478467699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2484209721500139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2757775483276268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9887573189252925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7789543915246802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.979361119521438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.543524434604842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.850076012068808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5301176299218839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8221489358287541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07307324892776101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6017532666429202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7914479141067892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9291171340634403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.472901052611429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1661974709574574, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.40217514029290724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23774160184834892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37454841280076523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020699719732397037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30200072622673524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5644037588654471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9033916591209339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3708631428630125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28282617344029926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8930635827110691, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6546324360780817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04928822372843511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04822462870247324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.045928513057944986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5596982101166252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7874814710763554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.626679989951721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.86825001245015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5771671912375802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3601298049155919, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4202153131169142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7870368632309857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9536153904743854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42003394029244867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6375879383564789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8066307991108326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9902286190337777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9586746161676363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.69567394781898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3942884080795357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.53522774177752, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18639793486185163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18284564168048156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.691964638605441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9388511875482863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8481564113015763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8547615180143455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25912437334802063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.893962697365482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.027633053608645985, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9057988732221915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6984280993238536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6120890594237494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5372771261293003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13800855987313976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4404632538718125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3796001867197092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34802905865318956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2426075666434091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6698947372312181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5827780096282882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27148699289738754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08511469844747332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.871792593832946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5666981187553892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18055242531922278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6274226854508129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6563614287139972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.011861399401014383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4988991127355722, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5929480578861981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6109508376260864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44962549667932405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5678678599315257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5352941025095426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12162334676538955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6640134465285488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4553277243245868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6163186956697058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2934244390081153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5547754934858389, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5543867475719209, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.63452957584117, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0024430682518303826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18581901015922297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8022677140542254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7665285907655801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5923981478928635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.020863349597584957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7597169171609732, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.0898739113627467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8605926920061886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9648691898395221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3425113440162173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09893076001774048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6009022539729592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8256295642696037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9937114935266149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7072455747852398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9642676215158306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15267831771890017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3794867337527299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3396247973055935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2538873425579715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08901740201270703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.413691143704209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5767946097080432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5697488464355243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10468175866683738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7255576179983372, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.08847921039703222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9859537518293826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17976329850810147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2117861203719429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6609432361074925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9407900543872207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46960777523644315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4519342404210285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9625964568993266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16540203654941288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7330835609708386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21782079589802184, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20990079675761297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6507838723333126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.99308891220471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17179402686617018, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7590714697104495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08894229325221237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7475322953116794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07148152749688519, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8956743888036123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7180190975943546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4219897962584185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.641159001041729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.052127222630049985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022049745193033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07440302536331989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6107835466816534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25184439613584897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7226340495571959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43330748165658006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04908142755331513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7385777751990459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4510129067537092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5487507099275355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.520098602730237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6632228452974489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9376901202361732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5409199128131863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327456963023927, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8246707940872291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36755299015228693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6617220236547225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5888570266085189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.003250896360465605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7958018026858058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04395997405923158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8973939234350883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09915684629954291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8814918511061467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7999588823717818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21372644414175812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.805334336087558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44439506355135583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4766244135100173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19268453733391389, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13418172147607166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.961636851010516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07655611557063668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13461443821200825, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8680564483318114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7828517018988226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4064284489702592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7016675602835367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.834152737971928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21412054115167534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27684253283869253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3081149591201766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48623073762089764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8066423361512516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12628479390237324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15273107550341614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7287415890833289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9216395083964055, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6284798795528943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8332666566493399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6195587848600574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9548506530395127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6554824589414532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0633517211981387, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.40637437989715663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8824823347422466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30064447442191455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04483490901033371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06907898397635481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.023760839435618797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8332310576210431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6726168297672142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25060023056336367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9198266102185411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9653536971652366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30927022781471525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6471094921193508, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06783224207285721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7608371441209003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4065238359583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8358763580136372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1934286457212926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07056203017533691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9031952802416066, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3078567090731945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.223136921976973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5504782970786881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8568302805649279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4306131526133925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46158370770480595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.031844574217900545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3486284111978599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6361324607016219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9180635040475946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6289924159241365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7607183257636763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2936849220300177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561860239417241, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7807735086831544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16793973457306866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27126391456531573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7132639079799343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4374380710540908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44185813179926736, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5012996448259701, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.552911683660974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15546268238536265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7754356307944654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9169435089230711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5726732246457666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8185556202451223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5132970951683629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2486579489084677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36705216328118273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4108346349651604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2942913266024507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4521813758551936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13712004885581153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15816160613960273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7455302566006798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5601251435612802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32470776897971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40785629173877824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6156629952974206, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.15348823897865205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29923697614532685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4205918662033761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4602347123413624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7118970565423661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8765759199208354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11371622405657322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.679554147697847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03982914519520375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0009064458156060606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6910103638699896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5393881879688804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7170788364867899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6515126001470728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7865249122010469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01951774042552379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7752300279673552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9989032864201179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08240379795850639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14219333425361325, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.10145902768985549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2184112875473363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44147525413939825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5501734232117186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31151796032669066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0006581028682808299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6352143302259121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7014073439728472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16361762915606803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47763426774497675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5251202723951762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08678544765165341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09330204369148798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33372305432066196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2803020272608687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4275036899785112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04362094063622357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2972230422398039, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8626008089345258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9889114970578987, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.575933008779691, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9374119745479257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1628120843027474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3843591051317674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02019088083384002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1873122409736936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.839703082460965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6818541247538337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.365301281260918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7153627506986044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1570138197937927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40300869554655305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1285908102448201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41132944978282926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38932987791303386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7996050564371775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.973812149706696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32124750705878147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9528484567899129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4411755259792258, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.032235944355301305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7158556874259059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22054444092964176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4512897362190684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25036933261940364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25754437200694347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9866554543102208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16373877014908045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.897592322983247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9382767429247922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7064816657706283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8094390262328288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46255104802334013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2553895868343037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9968200002170688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6780228084867126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36078815864524727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9094691186642858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8562524240044425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6232904156362127, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.25112536744428327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11139149562234452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42850226899075516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7474638855398219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2016896458442532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8092610842400203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14451076657681816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47328961384929613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7069113091101589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25109267463799867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8308472786634273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5692467911543628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8154580824320845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5094980397892364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33728597353654477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6618069040869738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7801315988021882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3652552488547467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08594802744886909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6325977150378272, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6155030670830604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42803829379520053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022268823236008206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41240607187813927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4225919617090743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018529687405127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.406460221327539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42653665402798757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362377915190107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41939656078207177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5416772283116738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40006983314205313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4460476760669534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7995104027239726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.433622348187503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5434317656215464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6109268093701548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43534700636732393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6556735291240388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36354408934025195, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8050328241567697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.809835042493162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08440106804813619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26796083078333033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1966168377886015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.968631762808273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3637367072787989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8248700369382813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4245959644523607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8798727702946718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5789115654167902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.793670341258925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5079233657839906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5794867462165232, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7495190145067074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2378695703005811, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9116976764684743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.551722212871927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45593970214520185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24147688207986207, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.10740497409603988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35381360219897484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11516615216803361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6579223432515171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5897019256578044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4397089736262254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07915957098837434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3215985406324835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42474662687326226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8561743685075569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6328526286016511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47233799480144856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.96550680851288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9297422077427031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7984412423318634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31802974576392384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.341337101550764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5398887871765377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23534529708760865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5003166325102915, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9197403380020068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018433291198695523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10489188834820018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49160906382846825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3327458417869271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18055558331195587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.007849902060218072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11505470082079872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6329049308205599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10683492525500005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7085043134561009, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4752208767655359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9219684613616836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3834561717462506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16659149253522054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6423653902958284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2524133966318778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3928867355525889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9488333162224416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6091321713336948, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.11584946151480069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8579257815491701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08627567237266764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5114337607032933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38961384403742017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3447253558202179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8432004324794118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.503501228739756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3985627551789066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7130073108809076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2684548682017389, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4338160672466185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22486595506952067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.012994916646612342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9338052242936099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4939164410259289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3343420198176055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2758532804849274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8426993201119577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4743984922721207, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7458149544053814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.555039465843356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0994506389606995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08323045830900089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4178061472583303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22830792286686719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45587742661073016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34491770252351417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05478769715173448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5676657562797791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6159361376019594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13102664133868225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5195934088270822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7428246866674413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7222894482019553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4511205627503503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.636906778886809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8426763103664898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2966397672659056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5054901314473841, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.49917847003741933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8452866549088598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18511713073795932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8205544794979733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6765747749659263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0989527371235408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9032672590919617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6301563329331901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9284272313485611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8892202863634175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7195375248663582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011705921380007478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770612460189624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8176603706056034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9811579001441346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13714163610764984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3982963167806519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9170847631757892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8172323565130435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5446219516245854, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.33809951250196835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2248080753445978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48033722729450523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09047497825387407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4477588376783932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.294498376691233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11515392012714454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025187284449438074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8533098190269417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2694245557823973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9119637943065997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5936025820154744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.112956641251174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4539233040872608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.149113717154848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6687836339641282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5310153946131568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771687868907258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22093818214659766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5975530422286133, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.25656582052977006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2776924245037484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4002716771172161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7052962887357037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4260248561225801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43770033502666084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6841509503793333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3127510757025189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15853212834959707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9147601702243873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.559014439860029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.571362091111163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02863210793699822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9026591217000051, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22025806223982425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9885085120050188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5881269488815075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4147672157377529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8979165196230199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.019566809785172667, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9669727558014325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31077627215037196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8952906639131379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4192523982027909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9482408395478856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23851348177862097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7599729337293857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5666765313507622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0021638069099643165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08186402002619309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5608255276535308, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19889496006231844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.103238091883598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9010595773388554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5994923741447311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47359135321585666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4657896874364602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7877154429944058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6752784651527839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.051246904491390355, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.949285905240913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7418730026995868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10076586797631548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0732831983122364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6990451160895359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7727406844298152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.976767983257935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16132223795948986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4494121162891802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.660078640626985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7084392430968685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4200713750337366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8648882435893177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.632613864508075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6894439085685202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27273487726960677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7053780159483114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4333456267861897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17521724414285167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4768783876707283, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8987661041883883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4114223097535208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49839360653782916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01014041751384731, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8333760585855159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25763929691508247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.006133891549828352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6550983182071892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.855435807856538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3101866796498962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10480909922296933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11775323818892236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9725894837442122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7140625718003939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4179843034601254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2764210921930699, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7475213687204905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04014628772102369, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7905009060048847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5632797253573081, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9613539678070255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17709470995878407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26033128070702793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9973299592423435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7778464402248833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8797407731824902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4817639610497162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7272638573294588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3008491621567988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13743342647679446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37265622861248593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09065359241314441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8687907817268667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9048537467575886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.589255406698389, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8253380609792706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17463354447337132, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3197583332829681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10571597774371266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12281732852658411, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7031258090938646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5664274427853597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7253137987134655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8996431214404363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7194233056416801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9821655592628029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8577805530487512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35830800130688845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28276111725430497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22436907982242205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05157392281570883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.016809463857869966, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.044940753548274426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6021899891329747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8198681446016749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8757038303304507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11025319390802557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9899307063594178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38842811514420217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9808182982835065, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.941832656459173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6713127022186824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38652359503818734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7417595758586659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5848721214731294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4879623066529033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46710097238027326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6622559887912187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551860936859967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20502650346093088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33267962973949516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6956753551422574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6937816959381535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4125435078039841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5302271478074982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6884603732110914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26945442855708857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.652550820992561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27258042078709477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38348780803614724, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.43906386552260535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5729005763045651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6144439737366356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14007206828101348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06662437470604021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7330548333502536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.877814170034289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7931220473858278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6896299633661296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5524885440420761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09210058090981321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7275983290777104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1937684674797615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17085045229043772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9274033645099209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09743962748838508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.682979252763988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09953291953787624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4638772155937194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1888645569050722, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.375546615475002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5591144018319454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8650699979571517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8145864283306616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9737252282324749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08640018806642846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08788171559574609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6534723902361139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.494445386063489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8149801132587016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04561429657405114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15644870875924566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8083877008014768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9083930885016314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18597389930131558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4401727590144664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9286768799469798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39593141305721913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12921124783017635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1340950027199197, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9498893236927419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5907661878642192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3952110854125195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7433184800237018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6852254250422012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.747011274768647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5175203838103097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8146658815430341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3814017463056538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11146614364265361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.461670162388915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.932091938572778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31688324660791767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4854017261995378, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2272164138211632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7661807925604212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8492108641224498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8865927571058108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7524198268048901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5858025886568126, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4354911151067673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25917201435728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7472484347681962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7686905265959159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9192066471298184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5975471413315769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9212685169727575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30245152524962116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04808344383066343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6636213464712253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.689483318287901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6884343093944507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7710841113037725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5690975920309966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6763852834473711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45533793970121605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9031651248122594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4959680890599991, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9912150461235578, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36925901962412255, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7159874149073233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16901384502745365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38606562520452425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9819813147116205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1754983260765417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9187722130723328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29216960604704956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38944677103147707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5500717174618337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031199208331859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6805493940252338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.49668128646502385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5382782385621041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972214100417188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9123593653523177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37305962533877546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8954452484568207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5618510443993869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6488246563013342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05993558287682066, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.488858367778207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9006122905610943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7825028914877372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08086748513465492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44695119306674513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7122904551286584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.637497875486654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06224287536679429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39310544965037497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8957527393787157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8081211655228564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.844954015421153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7285907532302003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6938847443607898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4891908073117732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.923743645305438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38090061351101445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2888136050779384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5370478696497116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6346448298198679, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.012871364840237653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981258768680059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5703736331051663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06646143348810352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6565931765466744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9092176440322215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.027658720674760273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8263588717286556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8753579627478978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0566069129328155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32974850857315885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06861340032771723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9683598537604428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29872710963385196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32746193558052616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47559789711971967, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2741728784720807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7028778265620823, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0609343696926099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.515856964753364, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6897360591891486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3211640873240178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3577819697836637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.716030270921266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7977616651201433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6341635235894523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5705464516172907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7334924512568992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17901867810489125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.051628341924131016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2607098620785626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13786374573344884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9325547725330987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9275525315820727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5873551675608537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35223166464423294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6873492488033868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7384244120752861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7941239699736689, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4795196331633138, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5785585770813524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6606689924356626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11237919241892302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2586377963065307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8214761408047568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4010082538099402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18420939611011145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07387077268583586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43123019951103125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5315446681208729, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5200988001712183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305525091944127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9101333835149621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15994657613352659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8599042042043099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25285775879828365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6773902649505208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42641479312525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8180599562842266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8464164471990425, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.42971441723828807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9260348644564609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5783060901580712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9077466881427678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2336571634101523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6139635883795205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0038294051896670123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3746462729662905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3564083227549335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8167971872733222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14754007117493084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4528064424725269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4324542409639749, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6448987125988161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2990011015893421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8649301633735531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5380843086253164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48393840507266983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7298477319672938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12498788524178517, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4512952217713304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6661102122695837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6974330264234343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8993693653233077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.059520611768153264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22048980764827708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.053272887954360026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064914038531994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.278441081040087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1495269376708268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9075120255538127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1363825012998019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7833898083602657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34510640335248666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05122381067009307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7364991000348899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6567446153949197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1825264757757552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10004177542622594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7265481628685333, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8628322914022042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42808595534027827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.71253618271228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04047606311136387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8678988612798544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6534500958500757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5918956182663222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6127084235393063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46157442642006163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2090008917436963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10341298113944242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11776199398827814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9247486145651203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35335245079246547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6157149333774303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7799924484903991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06392373121811312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6663653641180445, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08818464363383027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17271931327791146, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7084463164269024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21820234218392986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.528962536730536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6851676381308656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31400867948637967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21896694515263637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4548621420527863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11140346372103282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7861270228805217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11592009584954277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066904847700948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6588601080262213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5373804539681744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2188262831080865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2876594541109816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8884231569490091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.003794935895768292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9153267978681763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2910288797743883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.017999835224599803, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6063121932974567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14399253025772407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5642118754560097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4206935219584804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3177543933653093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5206565150558788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48528124361121816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8151612543433435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02741081447487126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.045279144491672696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4259534403709513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5217265084682987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48369941341132616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7872933712507775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5629891298866696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7125597075517969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6563822436450795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8108946699908512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4839562945393652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7042478699323267, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.06821689052352764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1211576205751439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3080125770967219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9276652698851615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7738774791682039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2643155549499925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05995276283919737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02877857925021332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087306798191144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9448555277004986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22481496543233104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0478620034040691, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8334480568368228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1277927794265863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41936620138505876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45393929488060336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7820635896269847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19645646463509014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8516955856491073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5578077232920711, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.36211631287672064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5083043208867639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8008758559879721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8415691729689019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09927006065782917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9433038624744365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7311992480489589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6509923971575908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4180428051267666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.459415319160432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04253262367953203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7295928028401089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9721648436975003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6700440878061884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2462755258082132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37250894390195044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41096793390190434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0272095486061128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3477770796438957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09990483719023846, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8031225570654719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8678192563751139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10753123112662721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34822817800081896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432133143108428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825414466572655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.019645038602826848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14194347005390773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18440966666655267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8724222625908995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36322926716255277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03581564082322641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5221558162579798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04548234303999199, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8561521067262647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7854248418755969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5061697896455597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09152833488313572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3641199291263495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7940464368247884, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.26953741350960336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9889189845955932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4009841942657135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08505595039293579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1841111358826919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9410189586071038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44184288630754254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3470189502745795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41886334794573177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6310386554511436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3903405326182239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.874855757754071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9082946449647131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7168297133397923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.031943157585778925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061924522925647985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2852031032381255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38723013041046106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7980818673892571, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6429023274241192, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.660088141932359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.57960585250645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14146090468623718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2987923709691518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31693138884238636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04107169590313542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23404377652038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3926454396484591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19498063343753191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22264634723192578, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.020192855735369886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22430663827629438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9057149287402793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4226352408283536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8700102160932757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37728062648277194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0011450939969532836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6029590931649011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9613903520984335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9832169073078043, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9240145433003097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9766131751113931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3309253491213491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0840423272337456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26184227269871685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.297285036891648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.462822341016065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0473638698254224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2083634023529073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8363545900112732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6515117001515456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3811651437557335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12001211563823388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5298821768708999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.022386692694832178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2619102949691692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5484618377499273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7538459016492538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9431320492459705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29668316313662113, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8524849238866228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5500001167031483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.612163628035727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39477676439510523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33462194786344335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7854327764010487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9956079547547814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6826913894120654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41240048918565186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4496951525121238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04926139620458114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06791612540013259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.652786567855498, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39948512409042647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21258112920186156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9447722962789848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7697836648995298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30841553370868313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6250567719621529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7998293016428866, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3684698319950459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8056361424296117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.599746682552895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6946964188148155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1688133528386213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.679531092347331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6578191700871527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7905870911022903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2104816181497362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1381055871810648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5213557492258127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2432242301295091, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5459432807944116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8460803883781629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9513923726881588, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9605817224336881, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632117672165494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6114198780465474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5032981840980981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19851809835353018, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3557561389272541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7164169271957725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2156280681163878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13339939793473254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10714274115320266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.438141932674478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4032976050341044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6941324200903458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.774544702779868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8353645533878864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8712657857491035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35171453417197673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3220385196825668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48357168924464156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1804520605948221, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39451301984946885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25082225481511267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4998722049361355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4762328987652682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7345302314329136, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.29492099968725727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.744952749517847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8647719921188008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5173376724761929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.012354538070184828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2644415434207519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5221728007091211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5737269388567188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6819896839751014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40047835571954793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05164487769483217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06566173844260903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2047633967314466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9711669445424522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29076461521112784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6901111612471422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05763466019572583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1318204253086832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7355920472400186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1757574276329965, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.23293360868868396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33874753663737134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6592310721519063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31761066456686593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9446980151491668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7509390722112463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5186595475849811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21617491123445398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4718282876876574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8014318929686477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38683095122376665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4320962344119432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21779355286361102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7194598772946248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08585082624342211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.637131127538495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24842930841109534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3223501924381742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34121231381731953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1510674824749485, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.09745731461121276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26456288132433614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8483402262335753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9208238731833192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33734882921951437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.553152484553173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7509134853386554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6677782589982986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08599215904030322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8525525110057264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5361481963488339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6831413067440599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9620739939309764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5157331380682377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46644109354658236, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6651927182683217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9554020843594024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6914880418235538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8418193719209037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6497699204479259, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9725940613571251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46009012394425053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2149474087480039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6631794016541008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6176924034546549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09954055118825011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43061483015827706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9698558792876517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40561425229528014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5075465857038384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16369965085781102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45737164591515644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6435477403487642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45372832900120175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7314048297420113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6898022097084531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5729826116035126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14710301939276538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7545910019454507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3575616086445177, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5422567309783024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7030496580264367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3454524348965953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3284401951070195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4000643146173599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44439207218593824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8924654516521386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02149789937746638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07155116061624933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8011229570544551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8398108052971236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3671277176465002, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9543566320800816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34445042065021125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.553561046930017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8185085570116817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9342574342987755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3936438015246766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7915804561944859, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6925569736372328, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4461343919517762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8228185997910902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.711006930728195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29025378455174655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6806735191967543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6029255223147754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19505663744037105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2504426110067215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227648364811837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9249375197875305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6034634989339531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46022399368544953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.279429979956755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17175873380372897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9298162947001349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5900844256266815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10485539623842466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43351558119044165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.029924688129089994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6619247800363839, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3148711388374803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9025456148407232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3741002726865459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6206449013927906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29444902946053864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9722032337861783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9625837384137634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9035033120256517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11504934994792415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7323792057211367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7379813819061352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5960549638312975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.569292418731659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7709232806930897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7290108128834101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8473558315078495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3330640947603911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9889025504371214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9512271707058932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3569849153433997, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.13481722565476462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46723901778741905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7830546436317058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09921705877409281, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4322819999370229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4009817802129776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7910858592717669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8432722674608351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7998131261470189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3422840862070362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08072795729976145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9569034058822963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47676393161586295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19367502163384698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1322389927076264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7198346243970004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8515386899298021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6055447173404853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9413966609836646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5923862874354409, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4058918209775453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8664267516930355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41158881279144266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9285969699763157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8830082154494161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6361743989717352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8867220390802721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39603633141105643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9537043745334515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9350412070270875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9173346412986554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5967742731230834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5645926613870504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8222897560528208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9555125040765118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7195363831598252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.87070068420423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7768366308666668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5251375227260946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13842571659567415, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.634088294932261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2870627128635195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37408646527519496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41874223924551623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4240351154813953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9111737630712176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21067772119053263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27315092542402963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12484218804202118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21702166068287077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7345129131952386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3769103356994028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05938835673963916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9787576862642122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5319529856765854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44694732832638695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9530473141484817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43812439743078846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4551910930252665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.45003618119985656, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9771487507013308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02447893945388424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6265398096664065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5467653422135961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40879587606336165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7356844357288286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36243499043000527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4009102677479113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15611557419236943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34123372041654854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23337788333022313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5365876754268832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8441048834564453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16681634299964654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7605139141811925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34774748660156996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39380179637776513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.394468310384839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45617750895757414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7138080826103301, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.05273250285679021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.250680757783905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21514195211816567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6245558373292093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5471102839097941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9776602497390152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12747253993436636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05817375390695645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6227033441638599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9696437516472012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.803210314289589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3806236505505638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2978673191176575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7352739095785441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32769638882534013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12738719174751156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5737745281102105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2907389067232471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21611947357094974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.007480030895359535, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7295703316834192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19540157757372612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5850914443239914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4577428781406887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41317445345774595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5277473741132248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9831069254957645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12332177564935942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44188310322827373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015668626356157844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4230045746863922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8415565765487314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3119580524611987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9199387773210148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16815433973185834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.486798724569544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8051582190272848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0636275305550269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11333295807253951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9800844152806634, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9014318121951612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.668511381482702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.268237444525365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43044425960278376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5162590960863751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.166770819972885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3855823277523489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08082510502005413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22544494606861565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9074046405984433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08393465374299702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7021825845133705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6097420837538754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46199040659097057, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3830626889296844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.014771697735456835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5372784009673204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02756315834052958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5113308290942087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03280096558437595, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3896573827631853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8300434910481143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10889099262171853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7401147759199638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8417035387560174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1446576324733544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8392419378960068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.024838972918202806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6243784670869739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.513644865201009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7973044467122548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9263688262421439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1821795738891152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1414097116319628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07396399886264748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.538323625840176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.690515617894526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11282615791819217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08203283022602181, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4644564341654578, enabled: true}
species:
  - id: 0
    best_fitness: 7.906902983806656
    last_improved: 78
    created: 0
    members: [10000, 10002, 10004, 10005, 10006, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10016, 10017, 10018, 10019, 10020, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10051, 10052, 10053, 10054, 10055, 10057, 10058, 10060, 10062, 10064, 10066, 10067, 10068, 10069, 10071, 10072, 10073, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10082, 10084, 10085, 10086, 10087, 10088, 10090, 10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9901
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
  - id: 1
    best_fitness: 8.681389051766828
    last_improved: 49
    created: 0
    members: [10001, 10021, 10050, 10056, 10059, 10061, 10065, 10070, 10077, 10095]
    representative:
      id: 9903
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
  - id: 58
    best_fitness: 1.5373578117007047
    last_improved: 91
    created: 83
    members: [10007, 10015, 10063, 10091, 10092]
    representative:
      id: 9965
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
  - id: 72
    best_fitness: 1.2688793429711302e-51
    last_improved: 99
    created: 98
    members: [10039]
    representative:
      id: 9987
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
  - id: 73
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10003, 10089]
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
  - id: 74
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10083, 10093]
    representative:
      id: 10083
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
        - {innovation: 0, source: 0, target: 5, weight: -0.3684698319950459, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8056361424296117, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.599746682552895, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6946964188148155, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1688133528386213, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.679531092347331, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6578191700871527, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7905870911022903, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2104816181497362, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1381055871810648, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5213557492258127, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2432242301295091, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5459432807944116, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8460803883781629, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9513923726881588, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9605817224336881, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9632117672165494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6114198780465474, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5032981840980981, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.19851809835353018, enabled: true}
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
  - [99, 0.01987693161876558, 0.00020589053588761303, 0.001977628509360972, 0, 9961, 5, 6, 20, 0]
# checksum fnv1a64 42aaddf7b699a963
