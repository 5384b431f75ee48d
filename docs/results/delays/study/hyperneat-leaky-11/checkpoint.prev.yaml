taugait_checkpoint: 1
generation: 99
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

rng: 7677643330074511795 9864140683717121796 17273302712705955800 9304246694997504990 1334309377888551426 13924316053738225909 939089371480262676 13956967906604352494 12623361509251428114 17086719982455145007 15789982791165968492 6440530110271929529 4402966353806804749 10256188681540581380 17351628432177818320 13815006596843675137 1455764933337943363 12276246547470079404 6487850970509048566 17280450835888940072 7522746176418617650 14496070720251297477 7173783272956209744 895277006859614542 532147362442281225 14653197670661806345 15596900503117533228 2315722103503886625 10725860992378402944 4123853067450008052 17558974755413087235 4770746179261480893 12454463568414570899 8081085496164872407 18324651129556483866 16043004681779452844 16220103389066070730 6067689266713379300 17530010792234975101 875061995971043929 39018088181288028 8359852599005669793 2250123270658834713 16013458767076551224 7743096856806966685 13504395453867042997 10416910801329149599 12134232574400224486 5544191402192510512 13731775034660928952 5091207165450317973 4950872688362721687 3681693300374212414 14560884691866300570 9974896097274607183 12517361289394380790 5672339165488416356 5736535807943129284 9144259365451800900 635843729775708845 17074702936083851643 6107321242906874908 15761200831690913077 6528878470854874500 10590722098930710975 7587503990437173578 12597925086078478555 11890129486656451930 2655961524917982932 14663980991291632997 10881211561171913221 2013480691462595506 6760990353405801891 1990853365580884849 3719608341081210849 7273833833874256384 7590214333706243286 112835514353598440 14649444638411858350 2881923127290593268 5625437357715673435 11579832137514618143 13493902533767383977 16996063374828826125 17464178319837726232 11806226685501430428 3650027699333533663 14571971847294730013 6224021753367149812 17589870760839068193 1841895578684611110 12040527178061123199 16349723427777090963 9640420423436946060 5617648879234186239 4316110150386377922 15615163446864376272 2103664603548046060 11453609650638506690 9063459715537737622 9230470540921443255 4560007113783409503 15786210663507979422 14811305798532390615 798802263969952392 1447107028081587156 14237780812052811058 2103195884906910210 16387728310097150247 7631408423823091873 1853807530899579394 6494841761404051719 15701912197362908227 14425102469543826565 12978566242433783136 11221480497437346763 17770861246916776165 15792245347144492466 9486758352058763881 4811076037663775869 943272645308659971 10875473722278246340 18356535236007099057 2651288531319269440 7356568168924354498 1419279036974426219 11856588901278750252 16814282985203904672 12763699566246154721 10460647669004399973 4128086405902509505 14929866203085411828 4950010476920451388 15251113667182619826 12804591429036486779 15577195681800279669 17220406614191161850 3315935510529472710 3096449889635068820 15359688466454612417 17974784967513990704 246637813666785196 8855596742262943443 11631997786057924296 18043499549354346357 6450735381977789687 1191604155405059679 2168606827400243025 13524180343316604741 8957024800962935541 3745020714317850691 9537850267954590589 2375761425993657836 11266278123534684656 13284328738810257715 10493838991191487954 14170695791915087310 7925332474729958938 11822944817549536114 385480384572337866 2380049339709614553 18351335110053539599 15001312043057237855 3689429175351806453 17511522953652965351 10171289981199563012 6825190027842491661 13791005776431025497 10229621777076102527 5214973522069676758 2699002127936988451 10344054111005435752 4770782915055848356 14599721800344178380 6522826411819995312 11831013571053635570 6128215000766671000 14664724399468201485 5379639573634159593 15011826275391394180 17746144107946450208 5042566061593330987 1852432030732121403 18311335871991722358 17322088237681777049 3096240170487791228 7861835527684605110 13368958436967767004 4821178100701069681 10883751443213029246 10789033087646813792 1672238212230419626 1099854669203799158 6608179169553645317 6355220148062621901 10493819027039523780 8356500943966595710 14509585004239501819 8948982680381648090 4181789962046106676 15481916641623259675 3645879393347817539 593822723350117931 14091230451056853166 4323698457968703377 7962617895785922257 2468385921773090749 2993129008140899925 9479154421423917250 8461502234684648943 3448763378871454633 6192434539774045693 10106843272190836103 18029776423974486842 17862914910009437565 4692878634658394975 8631533093797939625 5370785727110124120 13766272261278705080 12021067110949347000 135376538007466605 1143587805362123733 3109524851100148281 3036502184939229563 143527934361536297 3372187659654799134 6359858519633986957 423223334129596810 16588894356944370999 11702650035800839446 5237935802386111806 16779323652411184680 7194035057720812345 14475477357917764346 10834076111099882625 14997418144285281373 489260556962792608 12096620718010556651 12162132900252261332 17816569503754756282 6911937703609991359 2017269576811515870 785477194394209406 5892676577011090359 16851708508724665448 5036731794125241579 12553453429961953937 13211187631353941758 2000557697337592412 15994374543460257130 6246214794598649820 8599217385289922936 13609838508829854066 2809858475921212487 6607986365846208222 310850600817530247 3924408663690325286 5503573282600875314 16603593603622436921 3474400811674995674 16953525153242007195 11277677208827703845 8903478782804081842 18220417769395040583 15447480259809327600 8241878243378180132 4022064749242571288 12670884284309482562 18424657394060168478 8793688841857337185 3440210278404162018 392841955835123341 14117822730372768181 4145300191885859724 3099399636007141746 18439817855495391177 3293434118083485066 12842410901275341654 5925178981528618992 18323197214824410177 11278937974217549922 3162089629678822224 3172623725655700754 7831709066757563996 740776303958893154 2511748814811363148 5568739163974761632 12068200229732755266 16578410361836655549 15759323616839545042 11175053692988329877 16557085584892640600 8410026977787501270 15486906497210679159 7820501708466958849 6320465514837002458 4804836290415541034 14815078186216832040 10581855886892137974 15551019057840476715 13545035821180682583 11072705662616474726 7559824087202706845 973150762448685265 3821260419142186210 5266786148454182549 2070528569883369422 1814053781812270620 15064888346083947149 1745351296987317741 7216154299249227503 5818737682890893538 15
next_genome_id: 10000
next_species_id: 33
threshold: 6
innovations:
  next_node: 12
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 18], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 16], [1, 11, 21], [2, 5, 2], [2, 6, 7], [2, 7, 23], [2, 8, 12], [2, 10, 19], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 7, 17], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 20], [11, 6, 22]]
  splits: [[0, 6, 9], [1, 6, 11], [2, 5, 10], [2, 6, 8], [3, 6, 7]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5648292745061867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5555924913419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7207362701730253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3074790459709837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.189888459171149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4212354041172293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8532814972524915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9477654457069227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6441151847151613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2383427505270726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4038055721117181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.2948693060070726, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13694601981323073, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.82260092537234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2483472501859647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.189888459171149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41090733604176966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.3382952300182801, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.5952504691048204, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8394553930387612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9477654457069227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.189888459171149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7121174926234433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.461403503276519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.639466944744878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9756908115818375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1426138033217967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7529522141416116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.3382952300182801, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5487918212352647, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4529111305060844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.536759658327498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3692119405882865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.782842672064553, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.3417366044812034, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.1490780271242267, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2318859444309602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.295820838705129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19810744204555908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29036150756098045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.73170155985431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3651355317892517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.9562998778297498, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011048963212080265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4975950684104936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29036150756098045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2999899754130511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17796642806827756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1385579472734637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7422799752862281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.44636986980675203, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7694090405624037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2712819488204752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.51097098446459, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.56133313971411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0435060025332428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6905839702775687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8699776750454618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0352377781977207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5136776661996233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4657282935427896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7694683207265476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8567475480297544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3407277784631556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6319575784200877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.7853048725117135, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.715534470276852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.62881371892966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504967677817177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108169741290983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.2079208066610844, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1627792155735985, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9062154142384204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4967686057674663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6410835263897374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1326445908754068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.49777315296399827, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3932284046256704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8075107878572392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29036150756098045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.176317355541236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7622731880347233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0768278665882984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7073389883357287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.15561870194838207, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37655151674771487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6333425084748474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29036150756098045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8416800015503972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.054110927410768, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.006412189647531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.774612933580449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.361414978582026, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -2.043196433510777, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.536759658327498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8307107074609053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5932670405153428, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.4591742797687936, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.932943612278759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.264698893207327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6397337866629591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413119782611451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3977200893658277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7790048245194705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.241072034488311, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.4752963698441852, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.061948938486422245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3554931717639521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3337475806211334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.716139708973624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.553719088842453, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.027963850327138218, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.32327013134054394, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6602864277828182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2255551550009636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5583969634500259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13775962949652398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5558857068866677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.733351582853169, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.14561136799536112, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6996114882769344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1663346553944414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6706813532877623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.286940468936544, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.4684295181617878, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2060896599733746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5326249225976245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.688274729402544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8332968565255683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0771796734601138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.3221137083259085, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0352377781977207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.36328573514348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5136776661996233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1930613835887898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20782082723238793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.3025699161199285, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.542695867116561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.229503132883489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.385299351707992, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.14561136799536112, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.266932613760077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.230429483281493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.473954466121137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.586589876607804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622084231676589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.485378421240071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.1100986536847388, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4294031939791618, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15405911323060661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.99962452727307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2255551550009636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.201748022158874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27928400217578697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6453870902323686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.201441825101548, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3994307325345932, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4921949819235594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6650224572790431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.0781707470395678, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2483472501859647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.189888459171149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20740412190586335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.3382952300182801, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4551097673134237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2370678328169888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1132848293192894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2046348773996058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2486283991142328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.514097881038064, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.5527844221757933, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2024921392055974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0816864422598576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0164771308063012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.44636986980675203, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15054398848704575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9176495779520069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8416800015503972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7791391114144173, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9582642643276844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15054398848704575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9477654457069227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09919185476088904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8416800015503972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7791391114144173, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.5285868426648241, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44969133888783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6376766141801403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3554931717639521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2383427505270726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35200848289956177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.6318797462340007, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8533442469650383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42564125259003194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.476335598346815, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6658075239829875, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.84675079548277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8856714421806724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.37778481062502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15054398848704575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3589734380261613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6944355206872385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9141176242822229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6965275339171255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.08459340040464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.536759658327498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504967677817177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5327064299290396, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9119894024516153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9577946937390871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1663346553944414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1227091725010463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.966435601919813, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12393487070992666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20217782021254882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3263113629575694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8416800015503972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7791391114144173, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1750135654754057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8812696986265283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04176624371515891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.41128600909187873, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5586302874568584, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.997906388010158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622084231676589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1663346553944414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4551097673134237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9369829985151872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.597994913216551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.08459340040464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2055635862144247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5493823044405282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2046348773996058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2486283991142328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.314747525311329, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.1497737740634716, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3658132031550292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3805554037098635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6320612438979216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3506777025680113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5284899802630729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3628651294568095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.902970558139039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.189888459171149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7679424073293706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.241072034488311, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.567442201844557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9705542574380743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.083034623755913, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4551097673134237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9041131105316196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4597556718498037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2046348773996058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4212354041172293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.127845731812826, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.1497737740634716, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6722456137708013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.013126794556610921, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.1274550007485176, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.663471531759032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.067711056466889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.849952664496578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6861389247180876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44418626259885263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.229009320561769, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.03613925919615957, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5758212161831295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6064929084625965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2752200525258086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8707740211131418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.24582134778254666, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4179959471783876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9577946937390871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3648472539800873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.443018600686047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.240032874895594, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12880773131631917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9843525089157525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11528083286766111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.553719088842453, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.14561136799536112, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2670321315980735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3760179361612663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.24555576124657694, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15054398848704575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5342387706683207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -2.168644867641124, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.026860512183744717, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5678114016975333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0386545934856883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.070332596912328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.733351582853169, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.2170655319216262, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.44636986980675203, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4551097673134237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9369829985151872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.08459340040464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5708853586389226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.514097881038064, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9955469574512483, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1700254920780475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9477654457069227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.892007463142124, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15054398848704575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34571326641838895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7791391114144173, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9742709598916868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.970594323374695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.046457985087726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4968517029867696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.733351582853169, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4551097673134237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.597994913216551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3208210014601323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2055635862144247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08228345980919871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2046348773996058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2486283991142328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.514097881038064, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.1497737740634716, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43740522957697303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17453408089983244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6392046083514562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.484639728706913, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2916446886092294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4522521454337159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9477654457069227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2925489498763008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933641993979406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.48538319570447064, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6717059237959158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9085701279171507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6453870902323686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.071803101986616, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0332754236390396, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1972664368732708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7965920610496084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504967677817177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4212354041172293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.241072034488311, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8984494818665727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1963749756251643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8608434861783127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2255551550009636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1662174786379693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4212354041172293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.241072034488311, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.5612114303007343, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622084231676589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9637670045896227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2015861358288208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6840725388414941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.5986538361427758, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1449492336438365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.012810422500142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25066721099722533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9477654457069227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6537675301736927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.363749749349672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3525663160205077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28801754870626395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.361414978582026, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.5276938291110889, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9577946937390871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1663346553944414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5333999894578063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.286940468936544, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8273932030411193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1236269753069015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.286940468936544, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.30336109153122487, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16422223009325865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2383427505270726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.6318797462340007, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44969133888783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.941871645662373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8930450521874239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.553719088842453, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.027963850327138218, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.6318797462340007, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504967677817177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7598396584545946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.597994913216551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.08459340040464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5468830085331695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5626500295140455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0125967259199953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.553719088842453, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.027963850327138218, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.5279633042615108, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0352377781977207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2641083082962794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09898174865987136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21646340264487707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7361663368495274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.791880007952928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.608790282185832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0979396471282565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2255551550009636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3092012818989707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7770511266551771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0437314599971983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.361414978582026, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2186177498307953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3075829974611306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8206221224940822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7080249944334653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3874505256923237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6729438214750694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057129991504826, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7477098272055724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.733351582853169, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.027963850327138218, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7454610067787664, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8874505247742195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.886894532103033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0903654219513084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.202039763411419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.17437836466311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.224744604750455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12849723531982704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2684411181720734, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9841039860261893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7250722523197153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9250950393072483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.503159168711306, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8786986085290487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18489839929896035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4272772194709855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25436681440445535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6134996064502116, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.023659940429743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48633025608095043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.335814987547352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1628676576004453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.473459383736072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9377413290121155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8416800015503972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.3382952300182801, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5445605874886095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2068799024111496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.230919737068711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6453870902323686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3893470736934947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2599363922035321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5769895120187366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.569979399988889, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.939322279517167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8135183796561366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5789940798891933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.5082578553734058, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4279496159556468, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27478687957672393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9764668954814635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0297769342470717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7222504735686055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3554931717639521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.553719088842453, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.08482378092415205, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0352377781977207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5136776661996233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3706200935551682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49852179634537197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9657995358866595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.254800450923684, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.023839582450257968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.259806712154034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8489520724947988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8026118654459586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.029979715071987267, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0433249261295428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.230429483281493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1784371565780165, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.2083818316621513, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 20
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9802
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9314854414315106, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.8333971766023205, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2944313312921754, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4212354041172293, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -7.488189681103106, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 0.46186027760205967, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -1.464095464117758, enabled: true}
  - id: 32
    best_fitness: 0.0007322387894023608
    last_improved: 98
    created: 98
    members: [9989]
    representative:
      id: 9822
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.0970716309892095, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5239444076097661, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3589734380261613, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.0749967767728625, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7043212808091318, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9902727439968696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8928884320578085, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
champion:
  fitness: 10
  generation: 20
  genome:
    id: 2019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7287757961213237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37975248927344746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3590817444132526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11392677580421182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9052221133079028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18396204196090832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25277410941527856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09950352833431708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7897086872642483, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -3.277402082927673, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.6269827468546658, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.654500831666248, enabled: true}
history:
  - [0, 1.5216870673997651, 0.020013559393106797, 0.15611489952866642, 0, 64, 1, 6, 10, 0]
  - [1, 5.416476272340697, 0.09023123487696937, 0.5872839167642574, 0, 198, 1, 6, 10, 0]
  - [2, 5.416476272340697, 0.059889460785513285, 0.5393677026943786, 0, 200, 1, 6, 10, 0]
  - [3, 5.416476272340697, 0.09246417420379062, 0.6568995468968017, 0, 300, 1, 6, 10, 0]
  - [4, 5.416476272340697, 0.054164762723457445, 0.5389325844365027, 0, 400, 1, 6, 10, 0]
  - [5, 5.416476272340697, 0.05431892592934109, 0.5389192731788196, 0, 500, 2, 6, 10, 0]
  - [6, 5.416476272340697, 0.05495607892626366, 0.5389094037655081, 0, 600, 1, 6, 10, 0]
  - [7, 5.416476272340697, 0.054174070144943645, 0.5389316569612843, 0, 700, 1, 6, 10, 0]
  - [8, 5.416476272340697, 0.10508743953778689, 0.7002932713523671, 0, 800, 1, 6, 10, 0]
  - [9, 5.416476272340697, 0.095230140432444, 0.6082368128592616, 0, 900, 2, 6, 10, 0]
  - [10, 5.416476272340697, 0.13745345936730824, 0.8078738810581457, 0, 1000, 1, 6, 10, 0]
  - [11, 5.416476272340697, 0.07052970862901276, 0.5478349272510095, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 5.416476272340697, 0.06734898907328994, 0.5526555801291867, 0, 1200, 1, 6, 9.95, 0.04]
  - [13, 5.416476272340697, 0.08119016860307529, 0.5680673387216124, 0, 1300, 1, 6, 9.8, 0.03]
  - [14, 6.275147219254179, 0.20480543147053942, 1.0264614090430542, 0, 1455, 2, 6, 9.87, 0.09]
  - [15, 6.275147219254179, 0.07912293054227777, 0.635147442051784, 0, 1500, 3, 6, 9.95, 0.15]
  - [16, 6.275147219254179, 0.10299202779902009, 0.6490340393186467, 0, 1600, 1, 6, 9.74, 0.02]
  - [17, 6.275147219254179, 0.13676659725656115, 0.7210711924702199, 0, 1700, 2, 6, 9.81, 0.07]
  - [18, 6.275147219254179, 0.2938046547046188, 1.057912269080655, 0, 1800, 1, 6, 9.81, 0.09]
  - [19, 9.98606657819619, 0.6138048111329067, 1.6775988458557813, 0, 1962, 1, 6, 9.98, 0.23]
  - [20, 10, 0.8350336193205529, 2.0457899960416155, 0, 2019, 2, 6, 10.2, 0.44]
  - [21, 10, 0.918095967336737, 2.006927322490813, 0, 2100, 1, 6, 10.63, 0.71]
  - [22, 10, 1.3057736209948612, 2.0868607263309507, 0, 2200, 2, 6, 10.84, 0.79]
  - [23, 10, 0.9991704204763575, 2.0368686359730104, 0, 2300, 1, 6, 10.03, 0.43]
  - [24, 10, 1.1408131082844275, 2.517632763562975, 0, 2400, 1, 6, 10.38, 0.57]
  - [25, 10, 0.7867285816265205, 1.994414396540315, 0, 2500, 2, 6, 10.12, 0.47]
  - [26, 10, 1.2493917374135708, 2.2649904077390537, 0, 2600, 2, 6, 10.77, 0.7]
  - [27, 10, 0.8953199750474097, 2.008404042641849, 0, 2700, 2, 6, 10.88, 0.86]
  - [28, 10, 0.9781255859428002, 2.218080569852324, 0, 2800, 3, 6, 11.12, 0.98]
  - [29, 10, 0.9908245077139273, 2.036546635366167, 0, 2900, 3, 6, 11.2, 1]
  - [30, 10, 1.0892852052443032, 2.1577680051922234, 0, 3000, 2, 6, 11.28, 1]
  - [31, 10, 1.5676529472534395, 2.3728975565027377, 0, 3100, 2, 6, 11.27, 1]
  - [32, 10, 1.794394511567317, 2.7264360155319505, 0, 3200, 3, 6, 11.15, 1]
  - [33, 10, 1.5990764266338722, 2.402054580924312, 0, 3300, 2, 6, 11.08, 1]
  - [34, 10, 1.1343619973231647, 2.196612607948895, 0, 3400, 2, 6, 11.17, 1]
  - [35, 10, 1.0432669108147854, 2.2956427413071454, 0, 3500, 2, 6, 11.16, 1]
  - [36, 10, 1.5888871127418647, 2.6392558682785685, 0, 3600, 2, 6, 11.13, 1]
  - [37, 10, 1.5122607714889378, 2.5652205748533077, 0, 3700, 2, 6, 11.25, 1]
  - [38, 10, 1.8063462326752926, 2.824257815286954, 0, 3800, 2, 6, 11.03, 1]
  - [39, 10, 1.6634856744578377, 2.7576002546673837, 0, 3900, 2, 6, 11.03, 1]
  - [40, 10, 1.4582096611380226, 2.4914828570605163, 0, 4000, 2, 6, 10.94, 1]
  - [41, 10, 1.344579045521933, 2.4323871140554676, 0, 4100, 2, 6, 10.6, 1]
  - [42, 10, 1.328889959061636, 2.595562874586226, 0, 4200, 3, 6, 10.9, 1]
  - [43, 10, 1.7342995095900249, 2.9054928944807235, 0, 4300, 4, 6, 11.01, 1]
  - [44, 10, 1.5008595159548532, 2.611758992036067, 0, 4400, 2, 6, 10.95, 1]
  - [45, 10, 1.603114548322458, 2.596195264220455, 0, 4500, 3, 6, 10.75, 1]
  - [46, 10, 1.886638270710081, 2.9277848116289285, 0, 4600, 3, 6, 11.25, 1]
  - [47, 10, 2.3011260027570803, 3.0313106404229764, 0, 4700, 4, 6, 11.38, 1]
  - [48, 10, 2.4325527166986354, 3.2342898797960946, 0, 4800, 3, 6, 11.52, 1]
  - [49, 10, 2.6703360259615914, 3.389355325533202, 0, 4900, 3, 6, 11.45, 1]
  - [50, 10, 2.8341552956205684, 3.609449832913123, 0, 5000, 2, 6, 11.58, 1]
  - [51, 10, 2.496915341091426, 3.48583939635886, 0, 5100, 3, 6, 11.3, 1]
  - [52, 10, 2.9548633553202723, 3.5392652529766, 0, 5200, 3, 6, 11.58, 1]
  - [53, 10, 1.9237404992164375, 3.0454504230573107, 0, 5300, 3, 6, 11.39, 1]
  - [54, 10, 2.3129670306142542, 3.335448549403782, 0, 5400, 2, 6, 11.61, 1]
  - [55, 10, 2.136718737190849, 2.9742616191321214, 0, 5500, 3, 6, 11.74, 1]
  - [56, 10, 3.685787913118783, 3.7970275031813254, 0, 5600, 1, 6, 12, 1]
  - [57, 10, 2.8651322283164156, 3.7115571076599307, 0, 5700, 1, 6, 12, 1]
  - [58, 10, 3.0698188594098856, 3.8921860080881774, 0, 5800, 2, 6, 12.01, 1]
  - [59, 10, 2.9169675382540627, 3.830444361212204, 0, 5900, 2, 6, 12, 1]
  - [60, 10, 2.6780234834584444, 3.5914678009097045, 0, 6000, 1, 6, 12, 1]
  - [61, 10, 3.6319239404447194, 3.888461253462348, 0, 6100, 1, 6, 12, 1]
  - [62, 10, 3.5177460382541335, 4.1661367404294865, 0, 6200, 1, 6, 12, 1]
  - [63, 10, 2.75200132944279, 3.570972950725613, 0, 6300, 2, 6, 12, 1]
  - [64, 10, 2.5664617991776453, 3.438489284858958, 0, 6400, 3, 6, 12, 1]
  - [65, 10, 2.449756776572288, 3.422905533272249, 0, 6500, 2, 6, 12.01, 1.01]
  - [66, 10, 2.147831200792288, 3.34739387323431, 0, 6600, 2, 6, 12, 1]
  - [67, 10, 2.468490464009694, 3.2942094609459045, 0, 6700, 2, 6, 12, 1]
  - [68, 10, 2.34871679006981, 3.347329381071451, 0, 6800, 2, 6, 12, 1]
  - [69, 10, 2.948694590615649, 3.7827551629239937, 0, 6900, 2, 6, 12, 1]
  - [70, 10, 3.1895718134538615, 3.7397164430753165, 0, 7000, 2, 6, 12, 1]
  - [71, 10, 3.7450835753854266, 3.9735738296719667, 0, 7100, 1, 6, 12, 1]
  - [72, 10, 2.8433428387537303, 3.7523206557787216, 0, 7200, 1, 6, 12, 1]
  - [73, 10, 2.3717338888297106, 3.546024009885025, 0, 7300, 2, 6, 12, 1]
  - [74, 10, 4.009874522341658, 4.145873510751706, 0, 7400, 2, 6, 12.01, 1.01]
  - [75, 10, 3.438064744267986, 4.054868190484976, 0, 7500, 4, 6, 12.08, 1.09]
  - [76, 10, 4.520146009270601, 4.182616128990321, 0, 7600, 2, 6, 12, 1]
  - [77, 10, 4.044687148160171, 4.0358338125283515, 0, 7700, 2, 6, 12, 1]
  - [78, 10, 2.9830264244824507, 3.907995418994816, 0, 7800, 1, 6, 12, 1]
  - [79, 10, 3.7277891249113395, 3.9597305174379467, 0, 7900, 1, 6, 12, 1]
  - [80, 10, 2.864827265085, 3.8284248152178044, 0, 8000, 2, 6, 12, 1]
  - [81, 10, 3.054648251259863, 3.651708654998823, 0, 8100, 1, 6, 12.01, 1]
  - [82, 10, 3.397341188008279, 3.871946311005835, 0, 8200, 1, 6, 12, 1]
  - [83, 10, 2.322623761533026, 3.517087216864977, 0, 8300, 2, 6, 12, 1]
  - [84, 10, 2.7357525097658946, 3.880961520980671, 0, 8400, 3, 6, 12, 1]
  - [85, 10, 3.7173795579353315, 3.8535785423364484, 0, 8500, 1, 6, 12, 1]
  - [86, 10, 3.835898693243924, 3.8426348552553815, 0, 8600, 2, 6, 12, 1]
  - [87, 10, 2.52572451931389, 3.593092815254303, 0, 8700, 2, 6, 12, 1]
  - [88, 10, 3.326746089442037, 3.919627986941883, 0, 8800, 2, 6, 12, 1]
  - [89, 10, 3.3234441562232515, 4.016467491847668, 0, 8900, 2, 6, 12.01, 1]
  - [90, 10, 3.23127213754014, 3.9566935534087393, 0, 9000, 2, 6, 12, 1]
  - [91, 10, 3.0031104869509586, 3.93708061690795, 0, 9100, 2, 6, 12, 1]
  - [92, 10, 2.85257209430098, 3.6015864516564253, 0, 9200, 3, 6, 12, 1]
  - [93, 10, 2.8887490895835026, 3.7405406231949447, 0, 9300, 2, 6, 12, 1]
  - [94, 10, 2.530415329000405, 3.412569713364013, 0, 9400, 3, 6, 12, 1]
  - [95, 10, 2.7711154505304187, 3.621810308474042, 0, 9500, 2, 6, 12, 1]
  - [96, 10, 2.821152436674069, 3.7558557345230956, 0, 9600, 2, 6, 12, 1]
  - [97, 10, 3.7297193010753973, 4.161823998152146, 0, 9700, 2, 6, 12, 1]
  - [98, 10, 3.7498318295458706, 3.959973624004329, 0, 9800, 2, 6, 12, 1]
# checksum fnv1a64 832f0f7941cc2f72
