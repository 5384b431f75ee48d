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

rng: 17279926130138807522 5336125289040010333 5192438374290185970 3525803111516309308 12869279027920704141 13388562042275595126 7704354053360155134 6688715268858539138 8018578853736085379 7646252493651253659 4664182478104377244 15796731609595645274 7256715130344245555 9096566924732942702 14863853487944937618 2935777670997090637 9027689278348401396 12175752546560836342 422464846135444429 12678344583776784013 10650796462768537926 3702997291729128155 2492675588799054442 9756408523685354124 7465991782677142516 15863634176434933819 2758910178174686199 13376190587766478944 2339946504345030942 5994152817901415737 8200236553145696634 1618047891635773084 17559386839431750851 11778349692005953727 2929619848027822152 2825900928436206679 1709139410398186973 7228571109583953195 14973905455604069788 9332680766384068755 15278226831247741434 6310048736440292845 2480869061601076979 16645145441113469956 9957042534690534548 7069339465800729694 14848277291585096517 9764499855638458395 10981551255988809364 17982268479346854015 1520685726367580519 6899410723942054436 2692141640373976623 13409273863560901203 13330081502798211487 13505633016101648199 1681669969269658006 6915505306985259257 5130912211613931073 6534628071058588562 11555662584176596210 15588713452209256193 7118648800498267750 15709041276757784005 5685031778419019233 2417331993382031871 2549263759026370588 6371927156888405659 6072120201269625647 13912078134372838682 17784055526768236432 7718604286556122550 2260213194095149976 5657102859960350130 15504978934234685995 12711707875782977920 15568024710399134879 4672355190038767589 5102256305291846533 17405039067982044376 3453513749439155903 1997622351948702051 6928667134410956304 8683601989089683994 438904711280957787 8270618703060272078 564418259569861878 16480633554086889995 12685265346444859287 1928814331490265161 2261681841549841909 7059827777413745753 8591194448643571027 15514715687501663835 11628323814427392765 15038877731992504792 13894492334500135533 2256688510354295109 8920615547328498333 5021090745348225911 12658291630308546911 4477448490866187513 14775518415888017366 3398384190250349845 9016072996576375770 17830848283995447603 588294311146341368 17103326891677123833 329047071567637254 14593329255010686664 3845347551409031230 7979954393779241282 18070945640689329148 3719033301628114574 8275604038662131793 13488367944934633954 17652076476445763297 9669181125825420691 10319729727162028503 8240837604879215217 2051621925790130850 9789359256586910764 17742863367371016274 9897664371561445881 11833757229529818108 10601310683542753275 14391761948313056403 8973847200178965702 18152160792444068504 8892665111086315968 5181047212533918487 11375627848178820871 15784817241422512571 14869068252046802572 3986461828750231873 15772420123653119219 4340304082114105761 16578020909696848350 17774675702344635112 12120719474602954323 3184945370597809471 13122636850708093259 8609331322729733307 4524265197751397287 6895891888403016303 2370432619376899466 12364928321703188515 15316138270176236053 9530647824444011598 12632831263092361537 8817890750044009931 6035435278764484579 10874923826012565307 2792715567359373130 8272067525347540912 162188918178892405 2023183052591304564 3906717146889820422 8997092297094367779 1297718771837628682 336570436429679109 15249307837288182301 585840361186232295 13445772061842480212 90819907028250469 6756522574083363264 10169190712738019481 12597640577394689483 7364553731936415693 3416351296653426487 9884846400472018769 6138069764063631568 9017437602393163713 1110686730443187785 12832471829826955571 8624191892258888971 3393537137892822592 1013442919598397925 1508907788966714716 2532171509499818340 17977857800358586214 8924106650692477463 17814983313153725854 2971099713451860371 7683728429423575935 398229736865106116 2083749653305116733 8015131004501100092 2343362439678088768 14915213948933615427 13944645961865134594 5029497477680500653 13025964085091006256 14882311070274818623 16792654156084512388 11888096012797661377 10625557038635891225 317977364780651449 16447176439101975818 3596918753159684435 8883012652118666946 8158031410784823221 18427062651505758540 17702180954437819002 9624498440906036295 9425897610707753440 10588478727332548082 5791322682060374239 2800616210413302542 3522412460405123292 14110500568008600842 229472245566737157 7268013411266692376 10751434992336355955 11386723188040596359 7194612348608076385 13108676788668362629 4369270385568851051 13894865087765943885 12017602537235366203 2482043382712924518 10419421016705984421 2310806492926841899 11218594635885441910 14640272087769280603 3525492759692249160 2853130122484721423 4284363633113218328 4397904064525327451 10489727747329391044 7072276468904169687 11550471217642717956 4025543073306046025 13098898149286526058 13740918149208545606 1230611170882557542 754215314817597207 15381242744386528018 17773467782192202267 17858051091525948059 11051660613966463199 2729692402638886833 9862284902776994267 623173693386411072 18012139129274995732 17160868832077565660 12061741799293480085 13223101957543620065 14459285690042630470 3713589508957513439 12783069952575626031 5111498304682623684 17541835937288602032 12864414157100649914 6688761525435964315 5574394872082999701 11821137601363171947 3492990919019347852 10203708055919528650 13199057635592971059 6714291031081936402 13514658591470497064 4534884593806706824 17225670703227629885 8538982988361982605 3832956865952971489 8798814007814676212 3867037081396074013 16189221633404589509 7101633077348948678 4923751139534873214 17236605475710487822 17898400982335261801 427516777496567004 14183317927942612412 11960929333084750672 2530874175824348231 12238786011895335744 14348667661151507010 3630351725748947137 5407562172139038965 14919842563949633369 2710090476618107016 1488208079150526289 5868074292239832093 5800805897035216731 5863945944792049719 4401431481745990572 1540893790158984029 10528079084689611776 7028261232493627130 4553273452348764880 11525127312834923898 13600245323170793852 15968506316830378394 14192361596973259872 6228667079374018540 18276803261708807010 18265092616365014573 7957679406771138842 8462364203432802795 4863955771451602905 3747171275159831364 3673597256240087496 8926272010586696896 4092326494093629549 5675455453655712491 1915146472045011803 2995764109941595931 8274239501059199971 4655840714859290997 6661553978884109316 103
next_genome_id: 10000
next_species_id: 83
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 9900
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7631078096029114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23045276196126108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29651368428608893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19160387355484176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.293575675742374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2958632820893128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9118785579240873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8670729498502867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48198387804470255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006130524792476111, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7286716047591142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.770988260526394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19313830600437032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32728636416067625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7417361512711853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11977191106994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3590566650560443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5313086108680296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8037803458954265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37834903212343596, enabled: true}
  - id: 9901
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
      - {innovation: 0, source: 0, target: 5, weight: 0.0026393405117643987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9606613999766129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9367127560720341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9305162916440357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5170770564550384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6180980995194651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28089360605333336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1446911102955002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.703572731564067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00790830944445342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18285289570606267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3509748062159075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7656522423244763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865083460168694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2896837529715617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.039206048920166214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613270013584406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6689833939936012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8580209867696766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9287393831640856, enabled: true}
  - id: 9902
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
      - {innovation: 0, source: 0, target: 5, weight: -0.33026282168709886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44567472661736374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.038754672464454076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09320405564707568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29701073771747644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26323060149014355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33992952599483717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2988488376679608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4338355826991074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6695074411382891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7116663500896407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7833260629795364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0654562299518735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6733782616342003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7291620523704683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8595497798553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9788820144311929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4995669527485491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1209560494461197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4747362514595683, enabled: true}
  - id: 9903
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
      - {innovation: 0, source: 0, target: 5, weight: -0.689730538004528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41141246492077665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22026286629293246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24254374779016685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6870566190258907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8065980315159968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5290982732943086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23550182981263124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2010377118660669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006044235655378261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06832457601437802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24545329672426397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1860254865844495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5860336605984373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7809323722888193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5106308274581508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8282136060038678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21697123733180068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7955166852945632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.797152016878389, enabled: true}
  - id: 9904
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
      - {innovation: 0, source: 0, target: 5, weight: -0.20651933835312253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8787877469427052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6806831636575292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8898702348399554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.048123471111577665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6993449171549464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9727176848924997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25793681739259666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014975266404748888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2594680455488527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4394801712519969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36156787853142447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02556453783118484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9783793538434926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2173213326317629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5606012107233969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5419173271254003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36201023457424686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0019210612152893436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6219101555346989, enabled: true}
  - id: 9905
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
      - {innovation: 0, source: 0, target: 5, weight: -0.1859825286244039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07954404911276458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.540788393653012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6809294760751083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1740464014634988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15364838888584553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21078932455996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9109118503208886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8234047445313077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8427593618794036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8710734271763434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3839548431720754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7366476735098817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9936181521872867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09579474529507026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6641064097139935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5473785413705319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9621373847989982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7353063863668328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5502021299006647, enabled: true}
  - id: 9906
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05165808074988343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8627403107961829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45556219838796186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.763126774685885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6356412786704375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.049811011494760526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2665070019596596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05639344612651054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23922641011961598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6718982077995925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8137054456295987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40434396759070945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.009405287374100402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016533626054548334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8776706832298156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05102465901022746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7335597896264805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6460886507446999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4543477845949764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3536241533862374, enabled: true}
  - id: 9907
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6317974831512783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44837146541097117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15897941722166364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5596832607586502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44740331659302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02293682101592731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.226086364935008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12666244002091065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9770234047755242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7355960729511379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35137897921170214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5455923748435476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7892854630948587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8165862388653178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7950375261907161, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5118513127365469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5261856090082702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4001667019212656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5477769570441005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6731963274211472, enabled: true}
  - id: 9908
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
      - {innovation: 0, source: 0, target: 5, weight: 0.26237646764519096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0721603264684354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06861818416418619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.654887330970152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8485634466553227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23098762661618188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4595072141035257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8833380944792282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9061280505068738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23830517448140554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3055882296653367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8611985167210456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8405457739671764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08102962764504085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.918176407539731, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6817047025912086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8464258726527625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7529550271326844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20289463571726807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10556942463055252, enabled: true}
  - id: 9909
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8961799492352209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8684395462836736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5413443075429218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24528356823362718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37831615425356513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4579101042820817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3459160942938104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35326575188922926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6576891316329236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6797713652108881, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5733250245259918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11808937140152365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27333349361031845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18093647278703284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3440256399835715, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2775391978535722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11150057121118606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.009766410003202664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025759842999245164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8824334294497862, enabled: true}
  - id: 9910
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06330500648497228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8832632888128453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1470687254939489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41109788300328254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5017887576134905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20105126988652633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607434910328764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8338752112364514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12907830225287253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21256652744819182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.565280151152844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9963710257487546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1894660517614013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23900729962702205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343683308899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44457153719891496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5641885429058042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9531496839061846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37915034916448476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38020725793202326, enabled: true}
  - id: 9911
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7939096104247909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.028505730821482667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2615849587451977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6607250417314074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.259588335288089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9787033363795319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06869645967141147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6330446410108801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8591594969225484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5542995396356618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6549978850940035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03906957692508506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9775790140575107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23314870943857868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48823459291383053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2432802952662061, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4153711353927778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49061514650620786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.577512698084371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810089245657649, enabled: true}
  - id: 9912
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
      - {innovation: 0, source: 0, target: 5, weight: -0.09941844844831738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8920879648609341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09703390251955457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3325297622721999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9483031150014811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1884920836060242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9469083000339609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40560272862743796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7136738216396064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8056663121237431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5753264681669101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7647331229746408, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.83454552893758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8149003139253608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00897438947749496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7018040859788706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9095338475799428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11177207718318094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5945270127846161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9775869577481373, enabled: true}
  - id: 9913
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5824977508279006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04374378990292427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8601601775501604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46557086485147714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12877934270989155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33220380457399545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20518337687125943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4868492083353979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48836290627265555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5547806328038154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23118092551945746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8664386244615816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20347635233378614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35270611769769356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7174330942215807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6606397573024734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4940765420695328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7343494126891341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9398556294587228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17266017902628827, enabled: true}
  - id: 9914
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
      - {innovation: 0, source: 0, target: 5, weight: -0.17130656037877934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38655034372815544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12769567102158175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32141140512267996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9378492808053347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23271600654251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13675105336954108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.023542345360388905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20780027792256117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9154244566621632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7539181074270078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4578288295255455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08903542839617207, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6579438536738211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6543442034911187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9020741141875128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04756164852051348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6353664923379956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6584148022406253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7273125654820591, enabled: true}
  - id: 9915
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
      - {innovation: 0, source: 0, target: 5, weight: 0.12838783365379225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5384935481312436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11848062406561244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04276665040956251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7714509286471265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9390694713191756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5178096074095442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5481673143588774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.130501002120045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1748314872688379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6616947991603404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6883239317141532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18994020339483586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3620714682367683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06862663440876937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6214153082076461, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8783377959347047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.016110440933922998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6659043212182076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6839872478508118, enabled: true}
  - id: 9916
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5675560281156022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49863427370717095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29992416659033716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6329916621463783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16910152752698937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6701761243470505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45867341988009525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3294794917396775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9899039691971976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41686665519418753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21700013346166114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.252219880169001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21025770693894108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6585262426003291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.657149246846745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.035797131789850445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04124712180665724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8275188890332963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9019752904410439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21057363937991513, enabled: true}
  - id: 9917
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
      - {innovation: 0, source: 0, target: 5, weight: -0.975872848139058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.928186301492337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3100824234197517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8796651901561745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.400577582551388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5463539191978712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7865467134668376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7238644951304796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20576605822246963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13459553193399088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6825494775655276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07042305415149852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8243702501919141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.609181828461838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31188610618290014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1671829345879161, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6029232055723279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22100965105381243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3267271716793094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4128725684423955, enabled: true}
  - id: 9918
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3165104488476449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9930895686183556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6621622958256981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9038693113273106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39519343661401174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2492791520510449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8551019326922156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7440878867596035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19179047712007447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8982543749970189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4606623233763554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2101477477744771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8539558188776433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9563768066040204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.963738916308488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7506110924491944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8809544906827975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36779675933553957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4225666528449994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9761141307192127, enabled: true}
  - id: 9919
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7380982638429909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5033106451027554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6526731203793488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48752350207807926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28237522960942574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49811967768236975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5990153812676566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5056085437519215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9177686476562108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3870746683513955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6642979405710292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6423889070785502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35681993924542277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7143242352198214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10638892386166132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10779390545758494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2816069524929261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9422307421641101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6107711153581841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3728981539932996, enabled: true}
  - id: 9920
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5739025339999806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11899946167884079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6583629080662727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9457454957000804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6377425616980217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7029931360813082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28271339578974497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8226294647676662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4885961671369756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5326164034252476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7732139740510124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2135060046395849, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.541081713387614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9998066265249708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8036819657865122, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18285311146634586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08233047717671815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4343437496271254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.77235488030281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6407591830647876, enabled: true}
  - id: 9921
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
      - {innovation: 0, source: 0, target: 5, weight: -0.26829507992937396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1242072993029959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9671483242008179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14162163787245197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1453972933924037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09417665720572055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12299305220798273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8232500457521905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06473487948524026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45832109675441757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46373133453696846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09610445372711851, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22822453464001535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08294376704158712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5213099561690757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9720434276076784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48153143411962285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9125955078650789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9516713754530188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9678071686396259, enabled: true}
  - id: 9922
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8297968478870257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36770237000631134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3111975486515608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6902196709141208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7601683541694098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5212723299972835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.825034705370773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9680953261089957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9409098418850135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2680845088781507, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04372424506457273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.019875822361280937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4850179847156606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3528534908828942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24358667533224665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43580594475140977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8469676640202914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9377490495612784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.018455043570655194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10673375579630151, enabled: true}
  - id: 9923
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
      - {innovation: 0, source: 0, target: 5, weight: 0.35374724345140107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04362522115211309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7792480836657503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.219718189606376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.332669923069538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3255873857891296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4635524231947947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5271875419318675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8566448502313697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08556767058885906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6180653986494598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.628738891446978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6879584580014928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8108988894181646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0036231445724896894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.599080371386284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2869816604172526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.283227083018021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2330491081536914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4664489021419098, enabled: true}
  - id: 9924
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2854354276747175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5367495704821426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5098396688205835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23500622065170984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09594835318616002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11566630601950911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2937761300671229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2522392121088013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11216816392389872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29055672688827805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8944906548859646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3941089831416307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2651199773268149, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15863361860048752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6655565482579155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3849064652808407, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8382281386284707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5400789506371655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.679077900618583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.845979134732348, enabled: true}
  - id: 9925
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8399826462977185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5081886014509394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10432252394775099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5435518544539235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43212009767976345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9290537765946518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8148014419755576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03863025202340897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16370124638018346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16523340834911315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6269302111975061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31742745774708725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24668435075921247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4947581455463479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6128347050926204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38613303223405415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4237159865697768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6066675153707919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4181514594621094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09339205932736361, enabled: true}
  - id: 9926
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
      - {innovation: 0, source: 0, target: 5, weight: -0.42887589464532727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3720453749533368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7462658358698309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4291529998120658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11448517458626228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24976990930410659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6005743352798902, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06445321862712228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2826336351093113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.958882293030417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3542680592759013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3418450167453315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1935826159064542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8112737470810516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07659289263423208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9136462129317151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5432916557410585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728942146689376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5675285477332341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41765771260398177, enabled: true}
  - id: 9927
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
      - {innovation: 0, source: 0, target: 5, weight: 0.08642730363030027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.907891624604545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12974064724210854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9057061967156634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2775779868454322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20584702617202177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3878913063034266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9902467685237246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8450913213914866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6655815839302064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8202793129277672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7878871843310076, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7529739575494636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9017608539795567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.031591445174952604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7734841148189047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5951158048524634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6789668225700474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6727279865576306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1633532110237459, enabled: true}
  - id: 9928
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9726231459063119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10768001936397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0752410641496375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7388449208878196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06782316423629364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49540111496341854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6840698641753966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4914945253467111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.817601086032901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7290913287313909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22690617792846712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.036490031399039724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40565391791791483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6573268968758428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7452334749320066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.271072240035072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6807735874262608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7910250160376302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7968951890104701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29535890543985066, enabled: true}
  - id: 9929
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6971051314222083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8564203911034367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9562562287443992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47828197113013626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.802066225966739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08336109064194575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8678661978657609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.242588613941902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25893974912500206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41714326090112785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34120998784873247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5709291410628514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7059986579769713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5832634312025717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7918532328111105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5820638418737563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32459467782720997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16603737513694838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26362744892695367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7428272641788383, enabled: true}
  - id: 9930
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7120172181422135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6820171543774005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3008895657033088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.537465641352461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.497281030672871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6785097065175387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8532543174743366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06888793904813473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8523722021117306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11263704473201175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8483860332793232, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8098875482847447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5250158939048035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18120045689737507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6133251051214761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.965523980385814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3770016451026781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06949026177836082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7932362796353147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0382855897727028, enabled: true}
  - id: 9931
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4731816629473524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2529621960511752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18513173704511643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8159001551743295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9568578121449232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.769595675662998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.016681327967077886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36675186511999436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.052832397159256805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08905282704559747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5373470268701268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8382233382478976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6947285523231193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0010943521158939262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44641631649287405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6026713047002497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9727388168717988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9156599982994291, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7971642949055129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14313213337600605, enabled: true}
  - id: 9932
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2334431197841147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9261675011051191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6144027542978636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7831238329875254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41252364607094316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22170968268691604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08215797529354485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2718840538120597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7017722111402978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2378221366021369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20626693906938454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36414052744598857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.054819697240907406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2569318023559981, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11929417493649619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9979983957490901, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4325841432860198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2837380511547989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015262074732739883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7764092602581116, enabled: true}
  - id: 9933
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6008962346128648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.016859421752178916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9293070269018933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9120228909812877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5343788636432154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7258332851069409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6695164062484233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5461418960354985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2678908974145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.799528520766158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0037435725525043484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11432033435255118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29296860669112146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7974334833200458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9946356193121757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6161415779027166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8434792258245727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48120121167798424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7897612508720293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.539445235550972, enabled: true}
  - id: 9934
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4234167150420891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.552299236350037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11183463887805178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7571550913983625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4127328148451397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9706642140160588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8434878678225204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7544240938799596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3765271794567373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6645798854415141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.008946134237051151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35176680110514824, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4407950137038501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21622246335692297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7796707253727677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5308287576613566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8248864447346282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10381191758308295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2601259420299291, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9583083405123491, enabled: true}
  - id: 9935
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7744477333325648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5935623559191181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.030551786588105534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9637686522202502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37134512317431656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.723976460750456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18232738399041337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.593238948500715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14859011541950862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15314265815212225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12839147232457915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2593146875929071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25317693929668206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18528718333305938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9686019455015256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11063069912276058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1553143833166728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41210519930507084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.00809248152496389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19421221045553416, enabled: true}
  - id: 9936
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
      - {innovation: 0, source: 0, target: 5, weight: 0.11270464697530658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04293119281970714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7593162408598102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2594277982530566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9178327078895268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20468407120461785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5316240295656922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1379439360521777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27086413878355775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7078751367523142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.259434125078817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1106676354818854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.388441587826176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7490585015850284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3217903920059457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5560142632896898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8665543044053126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6422404890077409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21307331374231997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8309189595314213, enabled: true}
  - id: 9937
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
      - {innovation: 0, source: 0, target: 5, weight: -0.840428176082034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4552959355668431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7134558199871674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21019500820209247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5687671832952053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8366390575396117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5011637880864177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14651273080031446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01815545252638695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19131115034838464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7771787502648158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4863038439260441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1827532008454229, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6709487806875669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9808798347662528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45108323662827843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.667642108153313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4722386169602488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39491470587015565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9392208541956835, enabled: true}
  - id: 9938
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
      - {innovation: 0, source: 0, target: 5, weight: -0.697829715545675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6630818183989868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6362756883646856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3289416010344841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3076667686186496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3207604006793847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43464104542091064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11180319143549955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9649477994493632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.881387490416812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11786323227754081, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24530636935678407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21204856411927442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8639861328055436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7451607084623937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3058319491891912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34530580010995426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27071416606291554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30819452015225335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3518098191348482, enabled: true}
  - id: 9939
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6978346304741994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07626733486264103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.816056728416422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.218605107222672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5263599703524737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23573154425348664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9227827505972415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7105886529520629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7958389582766714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.011745703817803044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6746591519340448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07327110311551421, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4566133238235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22551078970280813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5659019848361042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7477033274250688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21748721796852144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6241528646052508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36017473194868654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.889873242758503, enabled: true}
  - id: 9940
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
      - {innovation: 0, source: 0, target: 5, weight: -0.31618376797869163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4565366348512194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9787256195443403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05232754392800243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.938987738389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8651185744550784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4897352571740339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9667329451768554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38171822973434666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04983545879676554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8179576305099521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5950326820118552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37494511660742313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7223741932119838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.425374318411611, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44073930679967677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11981915509749941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7261785510415271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5875779990166405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09672478414879215, enabled: true}
  - id: 9941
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9840093587645273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9547416247451577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6778262114852589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1343198637937526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36711366287024205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8245244931562818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8638147001525887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11884141325775133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39187524216526026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7814091025738916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5180462354496751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7577144435716174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.001496070014916251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8588430144928905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10180792106906855, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.627017995055301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005503733473620542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6973483379619425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39533881186392916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9029000292059142, enabled: true}
  - id: 9942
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
      - {innovation: 0, source: 0, target: 5, weight: 0.15647931455720943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2314325299380997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7923169828852816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7986308643125637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8104900364992724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6316665500102354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20093190647503856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7123362801629196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9381667168246077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9749969534829326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9215965019738841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5808351851811553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.370420425356631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9379759131779184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09534367234195207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.723166472119819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.022209021156847086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15136780074249345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9277706365706042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9457181976728033, enabled: true}
  - id: 9943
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9962300343355335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40347860856219064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47677978415847355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8891733823927168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24961238095296068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648299102583995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013980640158356872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17366973063906754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.861543104605325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07989020807686198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09117174825568597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8438936632366469, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04651046469548259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12446641199781916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47041042537075195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6428377351749486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.832226994536801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03743762826486163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14207128058174057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7303409302971342, enabled: true}
  - id: 9944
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9588393431528435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22300645092206395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06401300789102704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5725906010297475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2868970102194377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5224698280795241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.016412674749136213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7179396232794322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.52074717910363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12791458876723438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39805466368130826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4675148653167003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2940762946823814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2749323703604907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5619307939019054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2409531897437358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9377270958490125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3978621314476529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6321704507702037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5193135961366637, enabled: true}
  - id: 9945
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
      - {innovation: 0, source: 0, target: 5, weight: 0.09060020985412032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.544622007327916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8076162938312084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7101525873691485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7620155428028192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10376976905303104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0009240040801936633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5663302792581455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24800084129238487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4761063519989015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06976068706946004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6944887750496835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8719376454252683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.752344456302583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.42556516177970827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9743007573736713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5465579348261833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.818982174805694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7776126080559413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2979166231801109, enabled: true}
  - id: 9946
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9441217250453429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.739811461252331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5654577250258752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9247382311024344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5872997007003635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2835702767996755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6838179582551052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6481820702662906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780840202844478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2224232482975077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34554611729650686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6134761933349491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4760489479097787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24971683810329326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5158170957945092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14554853454087047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37505354992818707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3329809925833269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20700479791293325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2915317745625481, enabled: true}
  - id: 9947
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
      - {innovation: 0, source: 0, target: 5, weight: -0.10328175139308171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01805699016798834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30736540303633286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6938936056950311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8760832327070109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20043112682795394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3929111759694608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4944810406129099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9013329903692744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5540316966147125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4145281977461375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9787507213293904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7905320423647231, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27343181092548674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9081946702098915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12722652350882524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9916575148429592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9809051882589166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37289017715409245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8043568320798147, enabled: true}
  - id: 9948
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8800942073426052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12192593300846077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02859017689793175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01508311515467331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9861326961398516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8544664489005245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8811870972027098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.930259839996471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31357302288924993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2555580181803965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28734732632965465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9539082299165085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6371766245880444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4324847782429435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40826503488002586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8539569740942441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41055155348536876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3643252424033958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03895924179249821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7429595312854542, enabled: true}
  - id: 9949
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
      - {innovation: 0, source: 0, target: 5, weight: 0.26274013867208934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7435303372760835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24066150031419764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0677695301649397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10076278024437979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.880227263862263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0327515561269518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05886156141435239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5651841267470272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.991902892802214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10296992128714799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.429244959123801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6491661769012795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7202355561841336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2710709955298396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6950294334996796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21307787390845445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7212157027186779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.911692482875639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.275890093444894, enabled: true}
  - id: 9950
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
      - {innovation: 0, source: 0, target: 5, weight: 0.48966037400415563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.333300273698381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7233546267840036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6608502158597747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12135426911407099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11074821366365395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11561715570526876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8340028495399157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44961078585145553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6160974541835422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13416917281069773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9591440281137023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35042346305923555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37558898064179935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9415587101026066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14037625451473668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46953048806141906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.030790028288987026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5272016475302106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4467062090519023, enabled: true}
  - id: 9951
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
      - {innovation: 0, source: 0, target: 5, weight: -0.554131138263555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13212274776880806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7083463351489296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3749658089859744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7651679687646835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35026044854695937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23782408996450144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3009749745653314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8935003819062581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25126025370179605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8622199591067117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03205099469783268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5447989081023381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.376928962093241, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10151715259809668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05739449213353032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37484985035692797, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.00027281154264158225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.930029530342739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9562340504595117, enabled: true}
  - id: 9952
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
      - {innovation: 0, source: 0, target: 5, weight: 0.09519739030283025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8072568779419627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7856471821788371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4631636499280676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14869214451451795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24198790325596264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.738992732521699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12874462994253966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.678771467379494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2070993145245379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5002060703797802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04840518653703918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9058134349943361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10977346794549314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383521954663248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12184332792061303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9590225357379811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6161232353315662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3313337040365709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6598575297084146, enabled: true}
  - id: 9953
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
      - {innovation: 0, source: 0, target: 5, weight: -0.10793389485587035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08294007385882907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8226256239136915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8296849224141238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9108193531762143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9762076387379934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.600773440091217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6240475776329297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8186457312777415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3665866663596071, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09109143792413721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20637114194697248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8526456259926887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16040026219288284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9348184044080567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.967937871719698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06277750948639516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.971718569420305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07691988433565022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10848057850954573, enabled: true}
  - id: 9954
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6349648362107678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10009765919620794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47300545053760445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23590684361847747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03366472091676842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7123272744002171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6981103956453238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.024687722852371863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9324780729341962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9470314408843254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11259163664246152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8736747051674145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4132848468886716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02504563878919086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8967417973786147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3362803868241975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4724532813206743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5599274031836157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7495468745207843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6654383653860814, enabled: true}
  - id: 9955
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7182508642291368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7174265888133522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6959826208328148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8478027583957537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8436551673740371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47252460756384096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5219733360275942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13415405018061577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19042671562857483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7488925702533586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1820291236058882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36117172819136245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33040958715917057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25849484019302205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5487652097363802, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31818200960374843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19022586666778962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.016102559852512632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08513732391972106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09190838244871036, enabled: true}
  - id: 9956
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6684296891197994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9512150159395276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4461526349581024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9108028330867017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09872643676114423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03226828296177153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2121640405193479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9213123662264666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8409821304789569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9699657910564403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06857704788258312, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39731449842734423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22054712420559675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7861588355656475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3290246870270819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5236300137728451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8870008825771065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6062322380662326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.893238550916182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7985652761854352, enabled: true}
  - id: 9957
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
      - {innovation: 0, source: 0, target: 5, weight: -0.21382749841200832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.012600103285788311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.439399041303872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.788916097260302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6583976450029791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11476838357593011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9442632847994457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07752941399418711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6555784213477218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9060745890976556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6451455434053999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5733735965212168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.022991754556845878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2050013773633781, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3488116504452665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.012720317322757024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5481877753219337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7897338373842793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5446857499983346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5774546687691808, enabled: true}
  - id: 9958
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3044554576468519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08139714796491648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.561194161791279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14247744831174058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30969049593401543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13164449213856178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9408480566446806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1484408479848387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9217982233164186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8607650591951077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9139900311818647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.021091325904114333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6664466407934042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7658961486706941, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8741417336884489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6263660004545146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3737378438117671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08243040285393621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9299990355415382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.033965519167001856, enabled: true}
  - id: 9959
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9573030325656515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.903551288389806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31238903900271486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5896322997670445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2627461179561481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02769246754931909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1218417030178971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5716793564727829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07312451466033254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7631246813347823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4598655957231226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6688955703388741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.921911279355512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17778668247855656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3324069154981175, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9845854707752306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8518971612479707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.009403881890472032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9346888130884021, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3870533321582226, enabled: true}
  - id: 9960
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9767903614820843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.098050544039614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04585475019427032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16188432656125884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9336345200259029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8686412249207316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6748819761576328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2044277696633361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7556453787896693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8652017291930842, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6762633720934432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15365292411037057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.102891937785905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17981400547847426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.537003865225347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23117380425189626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6739846247213654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42756483982808424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9078584602805759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4187263057937438, enabled: true}
  - id: 9961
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2851515032180034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2282155610987635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3159002499089103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.824039120981225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2632295615572824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.096391553464372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5792076628439162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5012392705075948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.485339290764363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5576266951804987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8902047089405998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.424570564461199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9339932006356808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16957987181720724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8420249553516814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.719007689893707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17080612303703657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27877809657397346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3406190139387062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07058996328793277, enabled: true}
  - id: 9962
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3534830834195988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4666467651029724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2310458729976217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7951077268117519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9928977321709789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8507348231792919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.506205237189586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15291885354286516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02177086844494025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.036463931990976084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6239268089340908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14636225117305668, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.577566887188814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47180473930075806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.503930304102477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4583179427846986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.549801548375854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5015285367225735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9932009248340183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6374490469178598, enabled: true}
  - id: 9963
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9968568905603874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.518383528309045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14079924676905864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09800754133527101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7257744365900314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3494034549696501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37800546392501944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04352914969569799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26619571450067525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19847763954576436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5416454734416476, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.129540933607859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3891334676422269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8638825903979461, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8595186231817094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32561402219598534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04373320955951887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8898662836353644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37231933181557175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19110079967608762, enabled: true}
  - id: 9964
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8543064946397967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2640724813712674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6681773234825681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10488207020490248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6578305444967321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08370946603909601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4113271392864013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9071485669334323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7383711688835612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7575610219008744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8033096592371227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04101885522905513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7872525162775885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48704207568724356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3427975083243746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34686047074907744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7456298632575051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5834996971802826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24045739079459416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2244856619604454, enabled: true}
  - id: 9965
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
      - {innovation: 0, source: 0, target: 5, weight: 0.919728085320227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9522578942801181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.050352459912253344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4361873024442289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2640466012972853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02150029181547719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3543399684317847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12786199808822696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06002331641229275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5336540777628203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42512261646702876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4719306971171402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3135620764840479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6465380059967032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.844639751421751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8298198838362942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5253527944560719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21420070766847799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7543566486929054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5135895719355701, enabled: true}
  - id: 9966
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06875473818432454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0295412060064717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8757161781291773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6853112456993584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0009103262203431495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4380117714427698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4423620443954832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32469665304007167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09321654799850143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.604850700828838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8102638347970132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38524182127029705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8202440369976571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29753410175049333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16357649454248158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8593910255760666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9043975682415515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7251925073308694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8595891582127515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758862592665644, enabled: true}
  - id: 9967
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6795024511333514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7785277405111333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9556869838810298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2081294090080641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9976096128270804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862050130372532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4411862545944083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8558267579313392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02438381357191144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3689503241095238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.683598401399728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5105241777613889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7777845672471546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03310428588343228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2664282355199121, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4618816330448996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04542392654369576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2733445750133914, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5396459064024728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.294611910471156, enabled: true}
  - id: 9968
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5070570960411913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7982150250499147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8111281226883271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8148153629733268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00034810451032529777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8959427142197622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3109264470499009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4626815465386924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29701142251368107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6350474142345244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2463376354703486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20966287914800663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17011524797081123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18813320358774965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2870643666218493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8397769895470286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5556836916196088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.340089802045483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9918829637432649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460650797189858, enabled: true}
  - id: 9969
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
      - {innovation: 0, source: 0, target: 5, weight: 0.33073357567763173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8403251850587337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2107273183140579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1412497841870508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25949706259783634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7162851682925213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7414892900219212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8831948938495748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5618357775204665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3319655543568971, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09437279544345878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.056279466924474386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3348324496731374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27585530636423505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1842364907449554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8756895266323697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38853830002954703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41415581178478034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7161330924437248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1425859919909669, enabled: true}
  - id: 9970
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
      - {innovation: 0, source: 0, target: 5, weight: -0.0832534246246388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6796579775563347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9322554021393745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7098810654289107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44811673101457994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.323178778474291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5555823699928222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3130462513701444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9801990744365181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19084573162225427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20617331233352543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13075424364430654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9522384348685586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3633410808005064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8380822852872805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9970522953202887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5095415998236001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17438979271727906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5722848858500307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23597533352682443, enabled: true}
  - id: 9971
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6846288619923033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8919168803853053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7325109334484987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1661978167999485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7022949461248564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1268786261089354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.259358523831845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8261451181724146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31066965271825087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7310600003941443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5475978313731076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9834770888374607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08641934535330154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3210645513288175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08358955459657547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2265079643764205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48746285120227095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18274484296139626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9195245954605213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5575311632252322, enabled: true}
  - id: 9972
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9758708954954898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7844841395985485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4947786964051568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8314825193694779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08915743064527204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21916003300983666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04701120951269666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32869678808998937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29727006733860506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.616177871659676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12661284711882126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05265118030526339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9515577758858811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24428350238029006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7042673643022908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16634021027674617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15473920797165253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5270759048692542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9487961386033406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.824632401067606, enabled: true}
  - id: 9973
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
      - {innovation: 0, source: 0, target: 5, weight: 0.13696303051606562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5668644967122609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5932588192896877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2999996354611112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5474657048481926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2447909810342006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11767601851552856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7958271437629829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9567284295967131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8549079894169882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6415301638957851, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11183921750802406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30795697912710374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2181295292347445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2519613573961612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5635393820376962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6706420474491217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7112712391499745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27983337673602793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8125697028426326, enabled: true}
  - id: 9974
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
      - {innovation: 0, source: 0, target: 5, weight: 0.32220395642872757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9458366332836599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5919295760052585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05086377797465813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.609201977067583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5853496168700798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9510258408725287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29413224552632955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8995481067881179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20804109770483992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10478307977740564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.513511968969405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36842261502071083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8136433870648547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3670475147537786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09210999787334839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2997073606193903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14898341485182875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3441963037573894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.656768085569641, enabled: true}
  - id: 9975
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
      - {innovation: 0, source: 0, target: 5, weight: 0.1913149990779044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6426560918671835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9390819684242335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4164605909404049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9417690797378302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6815330124717995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.002058072002691924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7465472247122971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5469147020934122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19825761537138398, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6927309477507677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8833480610960083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1493159562724593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11681905927082159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35181241927429463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.377734946061161, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368103904390111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28331289965972584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.795553650317695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9206095884773946, enabled: true}
  - id: 9976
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5064380082738211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6065168128188885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7796279129845305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6575802758512224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5011521975195421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8093927042687297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06500869824977018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9335975654978441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04404052966991445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7548932321171318, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10313117630864643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.843615830937086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0034401661628800095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5666544727701184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8828190769359157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35521668805702555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7528222274533187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12300550292573065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9003159210628227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3562975514808244, enabled: true}
  - id: 9977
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
      - {innovation: 0, source: 0, target: 5, weight: -0.056425411148709026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7610234618134037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43522073521279303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.933686833536016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0012917496159039477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6841716311073331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0825186198357577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9272900978108283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6678808330380639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36835043581661675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9021199020578026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5482695543085832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8923521397767387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.834275394520994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4622731304975296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8250899667274372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45055864010609237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48158749757883323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7561183691842843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11371628055399685, enabled: true}
  - id: 9978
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3644300781746934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31315006163403836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39017445429742725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5197532652800698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.008048092148351005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07735664618500948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8969685058683785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46645491347869084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32660362927926156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19595432064709284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3622875646970818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7369248944573892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1964644364490331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8083976432355422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9258951523604257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09396811841721875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2691581879231002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44398567828697555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04290128102669932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42033780064079873, enabled: true}
  - id: 9979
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
      - {innovation: 0, source: 0, target: 5, weight: 0.016927344832733393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176005160462772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05204395815346574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7223296069623961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5439797277101592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47683799552367767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7250704567165926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19593507440089564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.140692803630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3731990797498088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0487160869726575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7543141041814347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8976560524390125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2802370345358973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7710040143840351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9179634012469235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2997693257003504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8085909919178156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2299716414347086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975749775887164, enabled: true}
  - id: 9980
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
      - {innovation: 0, source: 0, target: 5, weight: 0.29360752870969176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6235470015644362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45552784561614845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7868458020970757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9145418903985216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.408564171857124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.454938934930456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.056119750832539506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026305218568083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17509295995750995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15502502554825126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28514629807913394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06080221450580381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7950919678482395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9977445390794917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7544129428165611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6320233266800102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42764113114985314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42580344738732157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5577226192127487, enabled: true}
  - id: 9981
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3460369840750044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9976500460934155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3084943831178375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3493506467646621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3003683996310331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.016348771160570097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9692316931564258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8940561431438909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7075566374100051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05270078461280314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5452984252689241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07212114248535362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46164912282322135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9684147598544472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6233097751671393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9388167141460788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46286042517707404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32095385049597014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0924746881049141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6897402254685021, enabled: true}
  - id: 9982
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7426458701692189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4779846812670878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8205700031329854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022162806112714817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03990955751906555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7431766922230967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.037446316920960454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40558143533030466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48735265986629916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8387964511491224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4063530329810856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1817449119719119, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15309752123879616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6591946880063295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38278964678238125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8091472631335559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7303980341943328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9749575563563389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37413670326146464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5420316045368088, enabled: true}
  - id: 9983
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9967480953455738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28415690439642916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.513511562022593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16654876617728043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11117674807852329, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9766550790067952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17316565990568344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8506358788894293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4044459557836624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39809012268078936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23197052603647217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5811398777182935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7210183096741425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3911078191265125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4619749026339899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15348166543681252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.541962907915317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22215541218259638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3342499708048843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8683370176862717, enabled: true}
  - id: 9984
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6034330396335863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3417689201977292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240929863011004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24018606872988424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10901162413689369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6756939218686961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46792867942710936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5112692582887526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6974214140573336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3768321884022907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8413850488405343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.707317898162547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7037719130212934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16944381727623825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5301766870357782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11709926391271175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.337413163654817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2120420872117037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9620546766529054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8436277954090583, enabled: true}
  - id: 9985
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4475549992141905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16918027348939924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4265452223491264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5393605129627472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5062016464752976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3905722557624163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6781134446549415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029140449759287534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5256121202638517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9774818724814616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7498037727788118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1822616673631945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5674082983875699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7000414359768454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3249984327054358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8847763143233116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2693188544237468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3247412186589682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6927564215882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24088311058525047, enabled: true}
  - id: 9986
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5456114059690562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47788440914752495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35147827145684474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2746278376471152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31155220586470556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7213444591358065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9495611326971731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44560476179047814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6428366028927512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10779580770919561, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.020407615875881913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12319948542587511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18740909929005678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7390357486961348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16206941168379374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6831530343815777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7140032919613315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.984062736449727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2944102028700142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4700810906699042, enabled: true}
  - id: 9987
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
      - {innovation: 0, source: 0, target: 5, weight: -0.04790184463130065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6604573077410061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6265599044836112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4910727072397443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15897496824138102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.406591625878822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8165436653428171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6408866567222911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4900640887931216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13491054724390383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8479192927022523, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8439417335962871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7854485913422533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.354284581670657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3165715715734232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.759546092314638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.674148459765537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.089907309074303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12088458643905708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4130956321482351, enabled: true}
  - id: 9988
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
      - {innovation: 0, source: 0, target: 5, weight: -0.844119120192024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1477876320892173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8300511066587322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.483942380185578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4853672987951836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03160683939293474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4516181394415122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.763484048973365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8659699378887333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01904708428825641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15808513205884833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08237604922010378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.269663111030749, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14376235275508042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6655991481413297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9652410167832015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29008605298439916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4678778423299934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8570756625169254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9281490188476149, enabled: true}
  - id: 9989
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5726086739953118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20980715158465468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.700106703436564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6356304013706833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04962309148371613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9048172596799646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5932182129084698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9735456062814023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8866669475686382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9959668076986452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3734830542120602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9778556371834819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8094874663505744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05610650860865385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34885872289258857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5027442494514531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7485267348808162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8552323647865097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6550154448172953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3490358149957433, enabled: true}
  - id: 9990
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8225154371328214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38565546275607665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.562401286027203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6819308184819772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2774182351927479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48902391805312795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14501386012002504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.022314999128095314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.657162898157932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03251623320829777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3510274988243163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.005232205971629655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4057238630269209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7475896403532025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9599018799034613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5668947097028865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8691914628047483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32508288217700687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8886495889713917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1453036966744925, enabled: true}
  - id: 9991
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9856572803381876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.126225621913451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8383885011051893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9347882604691999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7117588138227431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4157972977462552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.003460057205857625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6621076827051402, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7151260128129988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9948048125077074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44999577503655863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12959038414555146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5808433646552105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24035141339384447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5733553345241009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.81808218760631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25925791365139705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7310897346337724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7536724622726747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7223047865899825, enabled: true}
  - id: 9992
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8024453241081841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7500217705612968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37903082921847986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3509310635644438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7947097280226021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24469038604894844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7115392047942535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14252031169231638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7023324422194164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.856959545134881, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07773112873176746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7389803370901085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3955304183608641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06410218191634365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4104412272190969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9793593668207354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03164229354437231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19990527478865738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8796563385979113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0006867935335848063, enabled: true}
  - id: 9993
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9994459749687699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8104112024319634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5487100564040848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48196033407039973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10262556895263764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.632307022016313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10087898297670184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8381626385602556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37041448602190274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21422517504233385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7932488844990286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6584505144635595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.548430360916915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2620380066839385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30518493207328823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8092682320640312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6804793584711615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6369191324734671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7062982165560461, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5802520980696773, enabled: true}
  - id: 9994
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
      - {innovation: 0, source: 0, target: 5, weight: 0.034226935258346414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4333832985916459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7236514006037582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8181532692268869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9453793262354935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34914304380297123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4650009756031164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9044587564344206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23371773845714205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5324696990885689, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06258968518151553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9427750905467756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.885016830021728, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15255490863757237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.79482213556283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3717842106557372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5108365690244732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10842178688453252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05724025028035262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5892851647950985, enabled: true}
  - id: 9995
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
      - {innovation: 0, source: 0, target: 5, weight: 0.023645348580666914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8354587321139753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15535540898037348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11435135553916931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4018232871827605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20187779169606257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021517496148682813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7006918298875882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8785355323440684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38163382564091397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5935148172396625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4483158118338306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3641385203652652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2713164334342244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3881624146864566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6343963726812607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6247701887623789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2014758639963523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01102455271661551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20644731959783758, enabled: true}
  - id: 9996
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8132295177736373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4785486543851287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5826515509275103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7999479765816364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09211604509123594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27226437375551016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03416122164162694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6679487709248888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029169353897926964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8623875567766763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45514346702537356, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21251906187955338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5432590448266472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39963060065601375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39403281506677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20037607435426574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2621441895859651, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8988419918444981, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5675137256766662, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9410028083593449, enabled: true}
  - id: 9997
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3787735268276802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42066076987363465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8559888040241925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3374626740687612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48988718204403603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1341952972891569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.704209776585248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4960777520753952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15545631028438556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23874640784068224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7956347174976752, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26459431516440324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.833748549163662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7241661727859614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8120888159403317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019577946996578444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.025135459878311117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26983366074786286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6838721582272254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7658962131926432, enabled: true}
  - id: 9998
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8263681228271207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4503995713122906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4882811414789259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5662548102027607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7291793840376792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15521360184686417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8854549801133618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12039006547352149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.193131090078825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20458327607059168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8398176420996122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4291949123757097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6570822480926499, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07600595415816502, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5932916979157681, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8829551807809985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24967298689131834, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4953880290284034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6328760965912146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25260659292613474, enabled: true}
  - id: 9999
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7900040665781636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7947413695532182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6590834017811265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4637501443623815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.695937201200324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7805436549339844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5088073806085303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14184120260525868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0866679881427328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2822687619802642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5723450723203634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7170286271686273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6496767358765798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5716146832088638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6358201062352815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04314056198122662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04650450595495714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8817388610769543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9203125206471117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25751352383744397, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 91
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9906, 9907, 9908, 9909, 9910, 9913, 9915, 9916, 9919, 9921, 9922, 9923, 9924, 9925, 9926, 9928, 9929, 9930, 9931, 9932, 9933, 9935, 9936, 9937, 9938, 9939, 9943, 9944, 9945, 9946, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9963, 9964, 9965, 9966, 9968, 9969, 9970, 9971, 9973, 9974, 9976, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9991, 9992, 9994, 9995, 9996, 9997, 9999]
    representative:
      id: 9827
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
        - {innovation: 0, source: 0, target: 5, weight: -0.638620965364201, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9964247489680695, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9230274597352248, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4193650971435723, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.12801404618822354, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3079869897980636, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3800016080042308, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7014130013431845, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7091973796972106, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7938178749021045, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.41416107266657676, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6839813995433932, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9685028952560562, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6277747668265656, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11305085299178774, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6994693648559389, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.36703872253323677, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2744431501153173, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.04062981157785073, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.19315882848836075, enabled: true}
  - id: 1
    best_fitness: 2.30798866627184
    last_improved: 4
    created: 0
    members: [9905, 9911, 9914, 9917, 9927, 9934, 9940, 9941, 9942, 9947, 9948, 9962, 9967, 9972, 9977, 9987, 9993, 9998]
    representative:
      id: 9832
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
        - {innovation: 0, source: 0, target: 5, weight: 0.4451590711983082, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13503124518752685, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4860244157633322, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6137369871527145, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.25292046588482453, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9451040890578697, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8080275147483655, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9258248425782494, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.47191512057363005, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11142331855141596, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7518017190689497, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.359475949572158, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5172475637509837, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5960708296864128, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.06209546407096678, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6370213204511879, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.911832580665185, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3678974327340936, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.36458899032892167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6323752121876494, enabled: true}
  - id: 80
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9918, 9920, 9990]
    representative:
      id: 9809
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
        - {innovation: 0, source: 0, target: 5, weight: 0.8767558121678116, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9430216994822556, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9065776257917273, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9144871391534843, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3982905063609381, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.15847942140539528, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.34892268779501756, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.519047142170846, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.20249500539902576, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8530857174985358, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.673817879680205, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.35628555635575965, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8564126805464631, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2482831337882725, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8615805243600461, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5971709670005085, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4619069886064979, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6290987659919831, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3279750903728669, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9718250952427621, enabled: true}
  - id: 81
    best_fitness: 0.0002485400432086183
    last_improved: 98
    created: 98
    members: [9912]
    representative:
      id: 9812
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
        - {innovation: 0, source: 0, target: 5, weight: 0.9738041321508573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9840737384198948, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.626552334477251, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.920037024569573, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2737473124035894, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7900364965714215, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5140487471683088, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6499092096004295, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9387903230259111, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3251027167998808, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8994654879247583, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9972172333472293, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.0775923786406365, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14614755333292995, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.734754600041279, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.937808716547692, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.745066414767386, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1543373237224943, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9796426771616342, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5108544537391619, enabled: true}
  - id: 82
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9975]
    representative:
      id: 9899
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
        - {innovation: 0, source: 0, target: 5, weight: 0.6640295132312704, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9472311853232018, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.18535457736512018, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.47169696731888977, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9474875572651209, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8584721586560726, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1742131710451973, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15643813553475705, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5367337335576396, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5552635612761407, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9869094072271118, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.43601731372911323, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9556652256134153, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5342005106915841, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.18223198877042868, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6294373128236344, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.618631533614731, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8402133862240213, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6723650227238205, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5942464735504849, enabled: true}
champion:
  fitness: 10
  generation: 91
  genome:
    id: 9156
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
      - {innovation: 0, source: 0, target: 5, weight: -0.13134498047286103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7294053855946434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1730489755492277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2890584532091356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11927986490135645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004460635344865738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37538553990623047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5282936172090196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8942265723851934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9761197270455209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1028768870098169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10844375746726409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037009943756510344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703114964616377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45408453721424036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6003733744305839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20166810678679914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7073128509497604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8281307989749216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.869031993703913, enabled: true}
history:
  - [0, 0.755371037383564, 0.007598998639916452, 0.0751546427074745, 0, 67, 5, 6, 20, 0]
  - [1, 1.9668495263486487, 0.022968757752243815, 0.196745482278535, 0, 188, 5, 6, 20, 0]
  - [2, 1.7357301007146149, 0.019909138383564864, 0.17331826483563245, 0, 245, 4, 6, 20, 0]
  - [3, 0.9784327360638325, 0.01742431027346108, 0.12208668798940296, 0, 376, 4, 6, 20, 0]
  - [4, 2.30798866627184, 0.02321814211626446, 0.22962962030393302, 0, 417, 6, 6, 20, 0]
  - [5, 0.8558497028225114, 0.009659510272244116, 0.08572865463631972, 0, 598, 4, 6, 20, 0]
  - [6, 5.280986602151591, 0.10127235713969039, 0.6082442328767584, 0, 635, 4, 6, 20, 0]
  - [7, 9.011085677297494, 0.12071119298945242, 0.9072016829759534, 0, 752, 3, 6, 20, 0]
  - [8, 0.641887283374604, 0.008582988306813017, 0.066605478978283, 0, 808, 4, 6, 20, 0]
  - [9, 8.047813488712228, 0.08229822431804928, 0.8007203337221541, 0, 905, 4, 6, 20, 0]
  - [10, 0.31888071357164705, 0.0032352442196214803, 0.031724552878691525, 0, 1062, 3, 6, 20, 0]
  - [11, 0.5376954372675395, 0.005538134133442008, 0.05350086717734399, 0, 1193, 5, 6, 20, 0]
  - [12, 0.3758060918973033, 0.004236154623398261, 0.037601492693307946, 0, 1284, 5, 6, 20, 0]
  - [13, 0.29091134775499944, 0.0031704737145672518, 0.028971344604396026, 0, 1315, 6, 6, 20, 0]
  - [14, 5.97924756530601, 0.06863123768134485, 0.6004703909263303, 0, 1419, 3, 6, 20, 0]
  - [15, 0.005158456348493172, 7.401854086595324e-05, 0.0005352205374498251, 0, 1535, 3, 6, 20, 0]
  - [16, 2.093476857767491, 0.029592537240898543, 0.22439691270587056, 0, 1695, 5, 6, 20, 0]
  - [17, 0.15657819926517916, 0.001986165593034956, 0.015885329352911596, 0, 1765, 4, 6, 20, 0]
  - [18, 0.007494835382724494, 7.884620249488364e-05, 0.0007460538149453021, 0, 1843, 3, 6, 20, 0]
  - [19, 0.6423093043352937, 0.011736800400006868, 0.07463193312172507, 0, 1990, 6, 6, 20, 0]
  - [20, 6.990842868317205, 0.07004992885814719, 0.695566986720218, 0, 2097, 7, 6, 20, 0]
  - [21, 0.14634419320786043, 0.0026122052463344414, 0.018418739859954774, 0, 2141, 3, 6, 20, 0]
  - [22, 0.8226619842531926, 0.00834506882185743, 0.08184800388520357, 0, 2224, 5, 6, 20, 0]
  - [23, 0.6418872770750383, 0.0064700671019413325, 0.06386274589003067, 0, 2311, 3, 6, 20, 0]
  - [24, 1.5296686915637447, 0.03765649743060482, 0.21649487154873262, 0, 2466, 5, 6, 20, 0]
  - [25, 0.8253899053017977, 0.012812477713804926, 0.08687383980139501, 0, 2500, 5, 6, 20, 0]
  - [26, 5.702048119007895, 0.07227892237383544, 0.5841027171903098, 0, 2628, 5, 6, 20, 0]
  - [27, 0.010292055095381626, 0.00011041131232971421, 0.0010244060371139313, 0, 2799, 4, 6, 20, 0]
  - [28, 0.12098257106356328, 0.0018450545101327711, 0.01303945465901425, 0, 2871, 3, 6, 20, 0]
  - [29, 2.579787741779776, 0.0325471000266454, 0.26455837564839346, 0, 2994, 4, 6, 20, 0]
  - [30, 0.19924993466173624, 0.0025843603979902896, 0.02019803093629906, 0, 3028, 4, 6, 20, 0]
  - [31, 5.514834733866146, 0.06729233908576807, 0.5550401646840798, 0, 3106, 4, 6, 20, 0]
  - [32, 0.18990025551921946, 0.002524968376292574, 0.019665853787192305, 0, 3297, 5, 6, 20, 0]
  - [33, 0.5566251077622953, 0.005815630231379129, 0.055407257662531774, 0, 3376, 2, 6, 20, 0]
  - [34, 0.0015971970417025393, 1.6247664844808505e-05, 0.00015889804425395302, 0, 3442, 4, 6, 20, 0]
  - [35, 3.183895673137208, 0.048418499878792404, 0.33378316463347546, 0, 3543, 4, 6, 20, 0]
  - [36, 6.832828109346247, 0.1050094029915688, 0.737087434666421, 0, 3645, 4, 6, 20, 0]
  - [37, 0.9075063601729086, 0.010303088330506529, 0.0907197580326197, 0, 3717, 2, 6, 20, 0]
  - [38, 0.00042199117505678247, 9.091002791537636e-06, 5.094344833420771e-05, 0, 3803, 5, 6, 20, 0]
  - [39, 2.6657374168055252, 0.048312677205655505, 0.3373496125721161, 0, 3941, 5, 6, 20, 0]
  - [40, 0.029815397428143674, 0.0003297263524595556, 0.0029753314487724974, 0, 4055, 3, 6, 20, 0]
  - [41, 0.561806614196331, 0.0112080327872767, 0.06982526689767093, 0, 4160, 3, 6, 20, 0]
  - [42, 0.24175695273979114, 0.002486942514089796, 0.024056873208394128, 0, 4226, 4, 6, 20, 0]
  - [43, 1.6066429830709452, 0.01623612407508035, 0.15984899262257954, 0, 4334, 4, 6, 20, 0]
  - [44, 0.0022448948840687573, 2.2755804361103953e-05, 0.00022334831063995143, 0, 4432, 5, 6, 20, 0]
  - [45, 0.375804098418246, 0.004794914457983513, 0.03847906118145038, 0, 4545, 3, 6, 20, 0]
  - [46, 0.0006540579441552356, 1.5447808797995574e-05, 9.102070083527976e-05, 0, 4607, 5, 6, 20, 0]
  - [47, 0.2688477187101235, 0.003055041412181785, 0.02685334983622358, 0, 4760, 4, 6, 20, 0]
  - [48, 1.4323547765933584, 0.014415620730815138, 0.1425099991680085, 0, 4860, 3, 6, 20, 0]
  - [49, 0.009938465809381226, 0.00011106397705696766, 0.0009895643352385935, 0, 4977, 3, 6, 20, 0]
  - [50, 0.1266276289889779, 0.0022703722870383632, 0.014307457286614847, 0, 5080, 5, 6, 20, 0]
  - [51, 0.07201869063461855, 0.0009303941041143947, 0.007307160774003408, 0, 5125, 5, 6, 20, 0]
  - [52, 0.15657819953522722, 0.0029689078305200787, 0.018861673678764432, 0, 5287, 4, 6, 20, 0]
  - [53, 0.004489784666506996, 7.67079867917503e-05, 0.0004791430746706814, 0, 5398, 3, 6, 20, 0]
  - [54, 0.00740352452706858, 0.00013780363696959424, 0.0008527109021419736, 0, 5455, 4, 6, 20, 0]
  - [55, 0.019877357764159328, 0.0002577349002549984, 0.0020143318530717012, 0, 5537, 3, 6, 20, 0]
  - [56, 0.5235834520419893, 0.005237989649984497, 0.05209568047654036, 0, 5603, 5, 6, 20, 0]
  - [57, 2.3342126908290193, 0.029650778464859164, 0.23855239280987164, 0, 5751, 5, 6, 20, 0]
  - [58, 1.7032768881672469, 0.021774553695007873, 0.17535196409930381, 0, 5877, 4, 6, 20, 0]
  - [59, 0.22390090674476423, 0.004512972372910051, 0.029314636433565123, 0, 5978, 4, 6, 20, 0]
  - [60, 0.6421193438341545, 0.01193577259950667, 0.07418500698383476, 0, 6003, 5, 6, 20, 0]
  - [61, 0.3432488258820442, 0.005201047445068674, 0.037819249826283596, 0, 6150, 3, 6, 20, 0]
  - [62, 2.9126137891072053, 0.031562410531896005, 0.28991575487150123, 0, 6231, 3, 6, 20, 0]
  - [63, 0.0007604432019967899, 8.274589813563227e-06, 7.588055637536807e-05, 0, 6365, 5, 6, 20, 0]
  - [64, 1.98624654419647, 0.019862713467136302, 0.19762901093272048, 0, 6473, 4, 6, 20, 0]
  - [65, 0.00011044104516276275, 1.884814691378456e-06, 1.1614131011732353e-05, 0, 6520, 4, 6, 20, 0]
  - [66, 0.9478100553900417, 0.021770087334628676, 0.12806464041504723, 0, 6666, 5, 6, 20, 0]
  - [67, 0.10858345283885654, 0.001093359955482567, 0.010803369588436973, 0, 6739, 5, 6, 20, 0]
  - [68, 0.7828909648276277, 0.010143920658540058, 0.07987283258334402, 0, 6811, 5, 6, 20, 0]
  - [69, 0.3943658956390412, 0.007557829944693544, 0.04662852961680302, 0, 6974, 3, 6, 20, 0]
  - [70, 0.0016879645324934533, 1.702645604935863e-05, 0.00016794080271938903, 0, 7066, 4, 6, 20, 0]
  - [71, 0.00044114403874985584, 4.508287194090622e-06, 4.38888853895012e-05, 0, 7157, 2, 6, 20, 0]
  - [72, 0.06266556629661804, 0.0007836846845462702, 0.00634938069445541, 0, 7247, 3, 6, 20, 0]
  - [73, 3.0415918442928525, 0.03044675483756141, 0.3026316205608062, 0, 7311, 5, 6, 20, 0]
  - [74, 0.5946262262862722, 0.007663505288089032, 0.06135560952621186, 0, 7452, 3, 6, 20, 0]
  - [75, 0.000375129022648711, 1.0329311698210076e-05, 5.069667240748532e-05, 0, 7572, 2, 6, 20, 0]
  - [76, 3.183895673137044, 0.04244622148767898, 0.3248039957030251, 0, 7619, 5, 6, 20, 0]
  - [77, 0.0022555465119656537, 3.57616027145599e-05, 0.00023919059914312543, 0, 7753, 3, 6, 20, 0]
  - [78, 0.49209554934619726, 0.005139380921793154, 0.04897406767714268, 0, 7813, 6, 6, 20, 0]
  - [79, 0.008979569333013993, 0.00018211520370375037, 0.0010967350972945855, 0, 7985, 5, 6, 20, 0]
  - [80, 4.5375218334604615, 0.04703969334584857, 0.4515824708463769, 0, 8072, 4, 6, 20, 0]
  - [81, 0.000375129022648711, 6.7764328622660675e-06, 4.257642704910248e-05, 0, 8187, 5, 6, 20, 0]
  - [82, 6.0556042121781335, 0.14108999986732884, 0.7578682959889641, 0, 8215, 4, 6, 20, 0]
  - [83, 4.171769380065855, 0.1450953240480011, 0.640466796626862, 0, 8315, 5, 6, 20, 0]
  - [84, 6.238553585396507, 0.07910362543779295, 0.6346934802754434, 0, 8414, 3, 6, 20, 0]
  - [85, 0.003007395441046789, 4.756555778581883e-05, 0.00031842708247255437, 0, 8526, 5, 6, 20, 0]
  - [86, 1.8029047903116855, 0.04110890353522181, 0.23885933386653505, 0, 8699, 3, 6, 20, 0]
  - [87, 1.9963158315442158, 0.03238561391929084, 0.23248118420780856, 0, 8752, 4, 6, 20, 0]
  - [88, 7.36591725028295, 0.09003828301530292, 0.7437309964076894, 0, 8803, 4, 6, 20, 0]
  - [89, 6.106113974464514, 0.06318334308205649, 0.6077036658188517, 0, 8923, 4, 6, 20, 0]
  - [90, 0.5847351263517575, 0.006072615663235141, 0.05818565329688765, 0, 9079, 6, 6, 20, 0]
  - [91, 10, 0.10024020173654183, 0.9949646076074028, 0, 9156, 5, 6, 20, 0]
  - [92, 7.404288910044826, 0.08915364139595644, 0.743041725060483, 0, 9280, 3, 6, 20, 0]
  - [93, 7.019095153742574, 0.0744024411918374, 0.6985910242477984, 0, 9370, 4, 6, 20, 0]
  - [94, 0.2171912781194237, 0.00217980433971385, 0.021609537100398195, 0, 9402, 4, 6, 20, 0]
  - [95, 0.0008612891634243207, 9.05709253024403e-06, 8.575980688916271e-05, 0, 9510, 4, 6, 20, 0]
  - [96, 0.07899822213535786, 0.0008441383122261218, 0.007862655487243173, 0, 9615, 5, 6, 20, 0]
  - [97, 0.0030074314904852567, 5.817571203847689e-05, 0.0003594463942801985, 0, 9798, 2, 6, 20, 0]
  - [98, 1.879712440092443, 0.01965661845123077, 0.18699776245219873, 0, 9889, 5, 6, 20, 0]
# checksum fnv1a64 3527476c9dea5e8a
