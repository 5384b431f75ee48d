taugait_checkpoint: 1
generation: 58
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

rng: 12192246793733881917 5233672385937718376 9972756216421965473 8007316266073381362 12194427351815421433 285019069708044038 13940066088780854987 7233295156442643027 16474273286399444693 11780880622680120307 3501007902318318348 2615961860269469416 6864746446170961866 10451357815186227507 6683197246144800113 1881142798981568848 12358774576802895126 9330039970590841762 10844644233940236807 9439168911572480068 9512706307962439418 11492329619209944396 14335566923746711185 13516987530918094117 15695872945156273732 1972472412749999803 11475543942647746406 14618256494135300323 15106406494591422286 10714546345344421714 6755754305206137681 17038812867837452247 2810047254851422544 11394429533920521535 10787273866187140582 7860937790317660175 14659230507793534588 16290864489780654011 11843425377886243562 471694189872952094 4728066055810393661 15387673333077690925 2250424591704840974 4206787561091185816 3879831161002986123 17711227436315463452 11885282508200090212 5106967440863813395 5061032365238985432 6541587539358774367 8095751277371377460 11140958601753998050 1196100493727563518 14756854407908083812 11618703934581654461 12508003888337019193 10578557376137310367 12127127027894038932 10313801642156444360 14518826216927097254 10157862667742239459 11129313432177355963 18108598860306443866 6181533113021093995 10627735589944936285 7664666596794256108 3227461283952399695 15064079428565457835 4575025302365627189 16009954243075726320 8939201706611261000 4661239534147930731 13285710607301161843 16733560693826555669 4893948537302699823 10691587068196583092 10320420800112369043 3519783465635403135 12726906193871410906 3410843965095673449 15831562481524493640 17179470379197810603 15827068324648915817 13880744337197170810 2220917222612059774 17487918474198591264 13973057207799324990 14772795813710236102 7805489942328875566 1719700423421551460 13830640725618815365 8010071164942522551 5959085009495531420 7773689567997285331 7391211184429394208 17478681216684122034 16309045901872356356 10626891598269078483 6871232248359896999 7608719320938390637 909621281451144291 13156916463181339477 3729839928416226937 11402666497308591408 2983000952962999090 15877674405533244077 16839015866559357014 8334787296380437865 3809452802084964868 13324546232955377558 11487816901393323765 6032038872320294608 16409191891691067927 11172671703892200253 14155782152849028743 9908189721740612439 5094859646864887802 2333617778826514331 13144240480312375117 3665024615271819735 5621216664977120484 12752381573582198405 6611953697112459925 13905192848362261994 6546338134721242224 15891300571442873341 711116285011132442 5726141911748465440 16097521987185725014 3048354662050005268 13921547876454896553 9033302937923899413 15146090518252100327 8604438822602662859 15783334374796918039 9599645548777107361 4201368128668394038 8645843564677022355 14730163933453057989 2120622672179543441 15907910483930496111 243700558585702075 453199753217580800 18244815124542165011 659306813795383929 6436436178044243352 2002937834061526332 16090853249732527924 1596062462465242582 5967326709580678138 17492801675623715505 17606364756161136076 6002698050341424831 11967377683445070636 10758215925389278858 14718559835033091794 3914348940510622338 6266144301312038456 8835021209037464373 7507472146006990306 10968866340326080956 979882286556542392 18359026767271336409 11013361741270621457 9328079533614912766 7010087346447143016 6411703042066679164 5299825748160428184 673335105026575102 5117556499614004971 13496540911969329345 8090476600169668349 2751921651369107857 14124037389124291509 4770205647335717822 1494610033906244223 16085786985693956710 5424747631200119573 3295864241963581668 4166991453705331355 14168050147558191478 11833543992396723634 15621279755470217737 12772654133160752358 5752432426249712892 15067735204330943027 9496618233634894859 5644622584402289341 2237307965359462860 9224304872937221762 18284448164462867517 11992180383734986609 3994913123545017488 8359570284237030717 10136490014397955158 2918678188870667057 8375839695194489260 13478761587920695222 17701492526734083537 10486656935122365537 11343160345977587075 6657130414996530144 5203197217410903172 17004183719395157330 12670285044403609328 11983236163719322790 9086810598665268131 17908332004763070618 10229563216872609311 14281936089840491834 10038887648136146923 9213357491176037259 11110875363452707454 15325041982157586149 2132767942030740287 10432082785463326032 14555304779746824706 11911315750713609865 15280218055687090991 982279946633283310 14210347755760795870 11391518079932104193 14134812469417533605 14909986295607189566 10770091029862380443 16249014407677830586 11604568585667401735 16029434244880853251 7847228762259804582 18253911067185465343 3689177207000137949 8633830463742919525 9022038719013910762 15760469381529293643 7485986119281781204 12660589870158922614 14112916218661709722 18121595436781161076 8712364139138005472 8285595481688331664 9653681308930307029 2182373797880176344 2894551227783781444 8312829719268598248 8739707941046261359 13194862489606792745 15227650690314582880 3267985009270388852 724534528112663480 10880878497775054980 13022675026884148999 12398135082297706717 11505800916448986465 1317951317760836013 17977777683037821012 11062472470961909252 9910673149170772340 12495186931225075697 3084439271602709276 5443664770146539856 1118024330988608842 15182402478522672341 7495920981697346903 15707174251164792745 3406363079875410328 6314218157793581217 16192990986430014096 17677011755708416835 16781983753696291205 12597790774567213454 13626337689226411611 13969324454321533620 472895848249151995 15083696555647462430 2926847383161860121 13464384600562583870 16871734556678867600 10734973794289601976 3237641096003875207 14262759860844157771 16922697569055345740 15889396108830063665 4558963066644130928 13470668072175253585 1922126562808050435 5310183799202114618 12705025126371492857 12919828349463517899 3653226325394332854 10614413984842152054 17735894187520605673 6158879655521647544 8887813875861747744 10562392663812722824 14807393132506588191 8474857503937268161 5617275328491959588 11090108055156925121 5824016486830474843 12758602388950184441 3275208040174641902 7913587822066120316 2115811637608760654 11643106699715382863 11682229255664263878 8210234265966525842 1793611936801418922 3182786979166544281 5538480258042366069 2394282089299457009 4980824472640020384 4061966724313843493 187
next_genome_id: 5900
next_species_id: 101
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 8, 21], [10, 8, 23], [11, 8, 25], [12, 7, 27]]
  splits: [[0, 8, 10], [1, 8, 11], [2, 7, 12], [4, 8, 9]]
genomes:
  - id: 5800
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5801
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7360999757334508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30985938960068293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7879199078925376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7006461117641574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.069979071685198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4845495763353573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2515914654819753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5103896858159138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0523465340161258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5082613288833149, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4266086562425482, enabled: true}
  - id: 5802
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8953111190487126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1304305891115936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9552675292095831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.487976571096236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6635838852408235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.034166925600249615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9783170288153877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530641226492164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.342496068370151, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5803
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7239117445116093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8666822788084629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3479464563321397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8674937384780441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3446769762659456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6533049924357077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9856885560700788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44568598021304595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7023643128770378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.952947820984433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6667807025484573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4175850880445513, enabled: true}
  - id: 5804
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8170521413228036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.277334938669098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2451597703142148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9967872542385987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5805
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23961228701942994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2930997919827787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8575116912393086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46883318976134963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04975921343250911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1248936230789785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.870881873719195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6379143731415664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7187442456991463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06481237338593604, enabled: true}
  - id: 5806
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8710577204563394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.870881873719195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7353282893972688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1665186923653257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22085410324399474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2631663025134756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.309014941224405, enabled: true}
  - id: 5807
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0491038993663224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9799535150339034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17667740717930908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4551470305594047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04316054759438919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6379143731415664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3114413582149188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3017398690925219, enabled: true}
  - id: 5808
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1065024731204423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13603658144734698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.771531105598009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.308098118271944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4551470305594047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.034166925600249615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1229343922933224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5809
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.231102776198033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7991319058720733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03481830064404745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.106046286633815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17667740717930908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.870881873719195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.034166925600249615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6379143731415664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6137364044729114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5810
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4549212934373128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0254549712711518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9813879921070767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16519491306160883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2515507812831532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16986419068968858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.038243471165251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7726023809409586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7678958863966239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.826501301106343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4690653445507351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.460515983581774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6120544302027062, enabled: true}
  - id: 5811
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4569528433522751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1787732311072252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7340226321384233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18950573207627355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6850640844899888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3299279425403701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8463548372160823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.179124721677123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9901845516941661, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5812
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025953163602033466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5643777362264801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6168782646253115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26339929151379776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.755252350862383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14096117227384475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4398550599315258, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5662070637683413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5813
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36081469606330474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48103132366783646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.015202479473014396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2515507812831532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35598543160646656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3706001459267485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1079536105593488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21773517198290027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615780006410172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3476576999754817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0475746758386018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5814
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7989399490393243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5645206581216321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8303141569475833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.135225687711094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7702262466865486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0419605534093552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.148536459029822, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.079149094820144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5354343741292411, enabled: true}
  - id: 5815
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3617984608173375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0373435846143326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.771531105598009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.034166925600249615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7344843335115647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6447070851679197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048864113358711714, enabled: true}
  - id: 5816
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.021109575485557905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8329604504793228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1137155713714877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.899088682353705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6635838852408235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0717981717768335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5897071869672585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0648206995880447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615780006410172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7412237179632185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5817
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5059239638591528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4717569259904803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3457865323803584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5231511599737542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9875356285864352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.403077449345205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.110907248894159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5818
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.362398032581381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7787911876181682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4551470305594047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5638799782554117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15791447744983883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.08723619226197, enabled: true}
  - id: 5819
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8575116912393086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0343359692265806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5114701875853779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.77329289993524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5157679644694739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.040960693205092, enabled: true}
  - id: 5820
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6022293926712696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7787911876181682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17723018530461987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0262554246207265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8316737373324878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2292085646970274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4265941712403494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02095930730756118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8343079771377258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1785528885776306, enabled: true}
  - id: 5821
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7105450821358978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9654725800518763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10793310915986903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23860382536638522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20817452158382266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42995719586551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46963928337826255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.826501301106343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42462053057468013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9658232980854189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9564521116439397, enabled: true}
  - id: 5822
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30411807691049336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8494056248028443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7489949633540747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.088686097221554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7110296849382295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4355666832388566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0583728635936254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1959704986877713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7358802301629102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1547831755466813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7632717211290523, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7844338434757782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.960729501326528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5823
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3524035466033715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5376178888702017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4353178995331581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40937053784757127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03432645350244995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.295872804711238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7755779887357843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30545422658287424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14593936906126848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5103896858159138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5824
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4569528433522751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3278210248184958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6222267896185174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18950573207627355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.658681085795223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2887697480005925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.182501961964201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4877731208644822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6679356908903985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7896745384025787, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6035128443179424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5825
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2515906441569429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2709637085403043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7326132385664953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1978811557527369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.664485576561811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44984066942568635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9806694411203085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7764127875129323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09014582659649284, enabled: true}
  - id: 5826
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7551887172919014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.774285512952834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.177573283003838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7844338434757782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0606616428855715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4971004422903715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5827
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2487572569199674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.025939264725752365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.048416069417016816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4294887035923163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23731902669243138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.176230719898309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0756604740441995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3123959748080598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5828
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.362398032581381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2817401013623052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.629214099548507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6511813094852199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.226657566038556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.014683520281832452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7412237179632185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5829
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5418901634705244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2001181660914995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8754256697237164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2291033906980287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3712883767355372, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2624428487794976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3677568259645962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0237124560177604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37173091823876936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6286187203598445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3777688890529965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5830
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7649791266918169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5776174892059351, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2553053110105155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4837186368868942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.993906660396582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7960861775313872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4048545205951737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8046386300699899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07419443519079683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5831
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30411807691049336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414092811471801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9085088570796888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12367158333208278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.896839387650231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8744805349675779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6288232824615344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6286187203598445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5832
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1388123615434784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5970626903418874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1248936230789785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7571387638219003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48126608151742123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9406734475015579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3677348980178446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5103896858159138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5833
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3633856250959473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5630361543226323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.055150679240058675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.237108918073164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5786996287554368, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5103896858159138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.64671075487877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5834
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8748748645948825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.328288828168089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7542339342140669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.521463470986925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.989160797123122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.382102980292584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.991749547623207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5318071852145352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5835
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.105032341153723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3087503177035148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9331578413376092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1971796074935543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9064554677715526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4408360138724774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5256556782534774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30228728214442935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5836
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.288336636040762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.584246612108078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1137155713714877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4143156589908946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151824928541943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9783170288153877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7678958863966239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007423907912493588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7776028085694847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.113852468146301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5974898808124585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1248936230789785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6660268249780118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.981113675548482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7339505811263289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07257969840866546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3190680750142916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.110907248894159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5136836066826964, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5838
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30411807691049336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6948236522015168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1116024076539577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9771940142828445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21539934073281042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7528261396119731, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44568598021304595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.310624587232169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5839
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.739247903676018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5107858656993809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39088725717529443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8276394677471535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0960588426528317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9210152060695336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5840
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.739247903676018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7702068107463076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39088725717529443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1216760098984673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8671970933358786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5841
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30411807691049336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.109778304982562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0373435846143326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.043536998001247496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22437085597107864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5842
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6022293926712696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.069734692428042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14980582585472246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29281010184691714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44525653503187423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2885535791271006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40879165829124997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5550314386328006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885383632510044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0852850655582359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0820707791271524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5843
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3457865323803584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17044801010729504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8961815507406845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7375611528231574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9573495467670303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2675005880570704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.486167948835867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2667056467589466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1355353986754687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5715833679896044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2876229437355913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5844
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.225287975588127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6984578269815903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3399529876069707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21978514244526454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04657225950956556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2018837829420042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3677348980178446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9780898829114804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.120953951070261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5845
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4812852896756498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47667781988167607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4572542048361257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3735758300108952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3686035759041836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.022725330837594038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9194308637909981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4845495763353573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2340263865697882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13572735156099602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7412237179632185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5846
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6547584500111894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.265466177898602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3276218979825197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3910631398201305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18328260428589394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10793310915986903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1261241165390885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45117338799610074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6344611767574557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9625161032203318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3476576999754817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3123959748080598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5847
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9666388833116326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8754256697237164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2291033906980287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12601224164316568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6578185879908487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9547902184567536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36295545014516806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16806529715629986, enabled: true}
  - id: 5848
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28569922366893363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3205564789893667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0720021458359614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4247627176051978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.199607448826782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4658005189074166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9155654340755657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2876229437355913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5849
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18161745439882268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1338263007770608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9264857642831584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6734764175387529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12105130794333607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44568598021304595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42462053057468013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5430037327027366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.302383861990915, enabled: true}
  - id: 5850
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6576429826627929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06324292029180256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2514422761545673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8671970933358786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0807762940604636, enabled: true}
  - id: 5851
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7963640889115273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47943574727285976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5312161892948257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8509910920111532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9746505642884591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4969312707718938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5852
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011441797656533914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.922737687376773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4047952239497285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13603658144734698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15140170944737824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3321582480995415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6636127754544576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6843599815971997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09157976541136414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.908522125046907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018565855933970893, enabled: true}
  - id: 5853
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8218099724265893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5289620230195244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8276394677471535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3612899225351859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8671970933358786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6960102653565374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5854
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17667740717930908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1116024076539577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6379143731415664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4719595353928868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31496851502579576, enabled: true}
  - id: 5855
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6149385077332751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7636102025851252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34402503929124584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2526524046272063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.658681085795223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7468504739802516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3299279425403701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1057957662563607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6679356908903985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5332471518795878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5856
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5183541110977448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09412964628183057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02024728841253043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.131024545476976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5289620230195244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03829387098464743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6803682650879097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04309253426256371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.847066122817993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5857
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2515906441569429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3278210248184958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.379280137796237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18950573207627355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7199085602935809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9088447501447203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3697228715339076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8024142608307789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6472558706574024, enabled: true}
  - id: 5858
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.320495610098263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.097631040418717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13603658144734698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.771531105598009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2699146412451226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8899559599798221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5192105599220251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23401678322208835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.220741056376609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4758313868953983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5859
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3457865323803584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8027968733384003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0720021458359614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39088725717529443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.939841615697168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29449277091385295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14640823058656938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1216760098984673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5715833679896044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8679097316164086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0929544138111673, enabled: true}
  - id: 5860
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.664102695656948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3167027983341485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.739247903676018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21900592583827475, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3183542848780949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1216760098984673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19202698786498718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5861
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14221512606011005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0491038993663224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.26199827395668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.943845605206048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1248936230789785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437213575084698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8965512896302243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1290950661677417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.172102145725658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5235974132225797, enabled: true}
  - id: 5862
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5976820482958909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07280574614027802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2969352763362377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6751432934232493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8861000610388041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6822886726117852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090060239830864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3677348980178446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5863
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3134528519224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8599716913409408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.505356387478288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17667740717930908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10802553960627204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8403769973439315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6379143731415664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8276394677471535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41859582953873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08808871855752992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.240408701698911, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5864
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3761347152113832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7507867880463299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7756738461656956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10793310915986903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.678488517644839, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.826501301106343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9658232980854189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25985149772842325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.906438492318354, enabled: true}
  - id: 5865
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005400131063012591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4772242096617734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.353800635996074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3500741836434376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6608319515974803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.506831047058799, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8163028829889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5034905531082892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.937562899732995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6001091497092672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5866
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.092070756997453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018496371632677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0720021458359614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.330017183153294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9896530676283858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.486167948835867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1223623299170915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443352836769491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28890890537806646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5867
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09183852762029043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4369249328340503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2250673269349659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1983148280547264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5868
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8338565136583151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6320525206027475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30271958477670957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4071020042209916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3146972341604253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3476576999754817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7412237179632185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5869
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7809760814680748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.584246612108078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1137155713714877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12506484840690624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2515507812831532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6635838852408235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3085320806438663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4803703631354806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615780006410172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.123628406215621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2162999717599121, enabled: true}
  - id: 5870
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06580222973481792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8624971025714436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18950573207627355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.658681085795223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5694997440023993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3944233217477098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1057957662563607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8168846004396104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6679356908903985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0757455333746626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5871
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7847430937697821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0040359786595179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2291033906980287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6883069187056015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2966218918366634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6286187203598445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3989166111272409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4568937817024301, enabled: true}
  - id: 5872
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6276690920412749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.562861662141954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18895576809852405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9263294903400554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.112782150361422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38017058631004613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5873
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06759943379504392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3276218979825197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6041560196072701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1288644443542437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2608003956422589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2291302417342493, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3123959748080598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5874
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.335579889281287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1137155713714877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07280574614027802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7539587258832974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05254249201583172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5783946721962412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7678958863966239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3677348980178446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5103896858159138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5875
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.494322421107678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0854144836529755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2313718201205948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8664161486209196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49372865877548255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40868077956149107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4855339358500864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6183379339201305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8540846380058953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5876
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12534585870138265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3276218979825197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0758922622169902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0494506431847985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9123937189799212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3123959748080598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5877
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35219767917854616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.805112564301302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24427817231238214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7949249508552203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8815028939669525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0441435353526132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4854588136092548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.952947820984433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5878
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30411807691049336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6297030205735257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.771531105598009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.034166925600249615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9252228864779889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2973509670874526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7844338434757782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5097018694799849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06580732597037414, enabled: true}
  - id: 5879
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14431436804594538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07280574614027802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5090597512302626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.055251138429540325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4071020042209916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.344820260981445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7158772956818371, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6845505342387301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5880
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20987771042008468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7542339342140669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5902252056624522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.00825329390827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4845495763353573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.110907248894159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2968026611773404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5881
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11073282851765134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4569528433522751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.568091796517833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15275676684821776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27126111841551426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2545413036170552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31107720319968457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7204430165817086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5672691385763369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9711765642556023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7167951621064332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40464823823255586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6828692710929762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5882
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6022293926712696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6375983428943686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30809190774798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5618871149428319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6078611866973036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.014752073161677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5289620230195244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6840919543274901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4713800930794472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.952947820984433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.082157287653267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5883
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10965668754394625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5194556652957459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1821233020251739, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.288866200813974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6286187203598445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36295545014516806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0815535387745494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5884
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37712743338620264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2515906441569429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9976323997443161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2835222335402187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6418497359244355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2385095092774707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6472558706574024, enabled: true}
  - id: 5885
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0919305479353536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.004433550522667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1137155713714877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15333740851637345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.994880281951829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.739247903676018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39088725717529443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9783170288153877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8276394677471535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9414133322694693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2921620626972449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8671970933358786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7954080809469251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42432289420652725, enabled: true}
  - id: 5886
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4071020042209916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9165451387867825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7412237179632185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5887
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4435266608482964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6022293926712696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5119240137544846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2964117448890997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38152280165822905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5289620230195244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9918230123046476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9116526841693959, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.952947820984433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5888
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8797072813251032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5661604170336513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47472323658114346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8115454807786433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5110839973815182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7950614260390441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.027072773806131933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1158137330112523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0019433707282796586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6472558706574024, enabled: true}
  - id: 5889
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.362398032581381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.335579889281287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7756738461656956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7787911876181682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23860382536638522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8418930214057327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8003871537247296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2380604342754843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42462053057468013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4502817294508561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5890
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4162150454324809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7289138660597112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.21467308683011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611092169023818, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9270300600945518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7915389604118706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5026136168489188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6520174894274254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5891
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3791521275627695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169894220644396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12235056309455539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5306473119249744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9617209292568697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5795840783880504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3476576999754817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3123959748080598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49293605154592046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2408399107971964, enabled: true}
  - id: 5892
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9749555128388866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.507710871662106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3344888159955852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23896623954393426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3818620546431895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15475587754627962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348678088843678, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49180502104544677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.160502976305855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1509752622793134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490558075380361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8540846380058953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5893
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13603658144734698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6240644937155844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46963928337826255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3157951420751492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5069344766028119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5894
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9779408888609644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8509910920111532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7826327615373161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8885842484917426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22351081214974686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0351700857150183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.156839846356028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5895
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7397114663411617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.868443194988646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5435530644128466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241523559213929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7994681851342355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20818573215544173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3622309736837852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3848769933039957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615780006410172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4482077769210864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5896
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3866356454544122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3103854159796584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.904541688093779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6536676922955924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.417655996883763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5897
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9269262555478135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.362398032581381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1136450828353226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7787911876181682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2791850823270021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43048175667977473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46963928337826255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42462053057468013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5898
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7738773560583639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7719093848353684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.738087387442898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4071020042209916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9765279629457869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5899
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.362398032581381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8575116912393086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7787911876181682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2935529500775114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.046728349166573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8202627589341207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46963928337826255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09691771080275441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
species:
  - id: 0
    best_fitness: 3.1838956731370116
    last_improved: 18
    created: 0
    members: [5800, 5801, 5802, 5804, 5805, 5806, 5807, 5808, 5809, 5810, 5811, 5813, 5814, 5816, 5817, 5818, 5819, 5820, 5821, 5822, 5823, 5824, 5825, 5826, 5827, 5828, 5829, 5830, 5831, 5832, 5833, 5834, 5835, 5836, 5837, 5838, 5839, 5840, 5841, 5843, 5844, 5847, 5848, 5849, 5850, 5851, 5852, 5853, 5854, 5855, 5857, 5858, 5859, 5860, 5861, 5862, 5864, 5865, 5866, 5867, 5868, 5869, 5870, 5871, 5873, 5874, 5875, 5876, 5878, 5879, 5880, 5881, 5883, 5884, 5885, 5886, 5889, 5890, 5891, 5892, 5893, 5894, 5896, 5898, 5899]
    representative:
      id: 5776
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.151251603382871, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4137945884576508, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9292689305381097, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5812531056015556, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1489282842182211, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.725701922884256, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0295474507449627, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.042811065825502204, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6291265071938843, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2005895855122546, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7451823851146662, enabled: true}
  - id: 96
    best_fitness: 4.532626860570997e-26
    last_improved: 57
    created: 57
    members: [5815, 5845, 5846, 5872, 5887, 5895]
    representative:
      id: 5766
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0827883735872183, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.63808762808376, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2362314584366465, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6191886060977165, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5059813119010773, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4402815121642063, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5318806661706956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1466869115811787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.4659257766294633, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6962467969551919, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8881533623797657, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9963129254240352, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3924432494700252, enabled: true}
  - id: 97
    best_fitness: 0
    last_improved: 57
    created: 57
    members: [5863, 5877, 5882]
    representative:
      id: 5746
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1044608483015909, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6891939776004157, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.584246612108078, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6849156653852599, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.471640030473354, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.42924051988099243, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.01481001779661728, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4770788373019852, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5919426939657697, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6862584987289181, enabled: true}
  - id: 98
    best_fitness: 0
    last_improved: 58
    created: 58
    members: [5803, 5812, 5856]
    representative:
      id: 5803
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
        - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7239117445116093, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8666822788084629, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3479464563321397, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8674937384780441, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3446769762659456, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6533049924357077, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9856885560700788, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.44568598021304595, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7023643128770378, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.952947820984433, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.6667807025484573, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4175850880445513, enabled: true}
  - id: 99
    best_fitness: 0
    last_improved: 58
    created: 58
    members: [5842, 5897]
    representative:
      id: 5842
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6022293926712696, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.069734692428042, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.14980582585472246, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.29281010184691714, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.44525653503187423, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2885535791271006, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.40879165829124997, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5550314386328006, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.885383632510044, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.0852850655582359, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0820707791271524, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 100
    best_fitness: 0
    last_improved: 58
    created: 58
    members: [5888]
    representative:
      id: 5888
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8797072813251032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5661604170336513, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.47472323658114346, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8115454807786433, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5110839973815182, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7950614260390441, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.027072773806131933, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1158137330112523, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.0019433707282796586, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6472558706574024, enabled: true}
champion:
  fitness: 3.1838956731370116
  generation: 18
  genome:
    id: 1843
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
history:
  - [0, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 77, 4, 6, 20, 0]
  - [1, 1.7875020770774237e-47, 2.162424281837297e-49, 1.8135516390308005e-48, 0, 100, 5, 6, 20, 0]
  - [2, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 200, 3, 6, 20, 0]
  - [3, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 300, 7, 6, 20, 0]
  - [4, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 444, 8, 6, 20, 0]
  - [5, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 539, 12, 6, 20, 0]
  - [6, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 652, 12, 6, 20, 0]
  - [7, 1.7875020770774237e-47, 1.7875020770900042e-49, 1.7785421104939052e-48, 0, 718, 11, 6, 20, 0]
  - [8, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 810, 7, 6, 20, 0]
  - [9, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 915, 9, 6, 20, 0]
  - [10, 2.437182754478041e-28, 2.4371827545801446e-30, 2.4249662226375316e-29, 0, 1074, 9, 6, 20, 0]
  - [11, 1.8772107666275497e-27, 2.120929042075354e-29, 1.8810463737277926e-28, 0, 1114, 9, 6, 20, 0]
  - [12, 1.8772107666275497e-27, 1.8772107666275497e-29, 1.867801129595698e-28, 0, 1211, 10, 6, 20, 0]
  - [13, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956935e-28, 0, 1330, 9, 6, 20, 0]
  - [14, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956928e-28, 0, 1412, 9, 6, 20, 0]
  - [15, 1.8772107666275497e-27, 1.877215523925612e-29, 1.8678010817890464e-28, 0, 1511, 10, 6, 20, 0]
  - [16, 1.8304774118723695e-18, 1.8304774137495803e-20, 1.8213020287015762e-19, 0, 1625, 12, 6, 20, 0]
  - [17, 5.0599729327236984e-09, 5.0599729345541754e-11, 5.03460950014121e-10, 0, 1704, 10, 6, 20, 0]
  - [18, 3.1838956731370116, 0.03354604460290059, 0.3170772687351504, 0, 1843, 5, 6, 20.01, 0.01]
  - [19, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 1900, 1, 6, 20, 0]
  - [20, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2000, 4, 6, 20, 0]
  - [21, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2100, 1, 6, 20, 0]
  - [22, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2200, 6, 6, 20.01, 0.01]
  - [23, 3.1838956731370116, 0.031859338112446366, 0.3167916347925049, 0, 2300, 5, 6, 20, 0]
  - [24, 3.1838956731370116, 0.04846199208327218, 0.35588745739149685, 0, 2400, 3, 6, 20.01, 0.01]
  - [25, 3.1838956731370116, 0.03203831042299488, 0.31677975753309734, 0, 2500, 4, 6, 20, 0]
  - [26, 3.1838956731370116, 0.0318389567317363, 0.31679361958290864, 0, 2600, 3, 6, 20, 0]
  - [27, 3.1838956731370116, 0.03183895674560388, 0.3167936195815146, 0, 2700, 6, 6, 20, 0]
  - [28, 3.1838956731370116, 0.03183895678795771, 0.3167936195772571, 0, 2800, 5, 6, 20, 0]
  - [29, 3.1838956731370116, 0.03183895674279338, 0.3167936195817963, 0, 2900, 4, 6, 20, 0]
  - [30, 3.1838956731370116, 0.031838978038635043, 0.3167936174415561, 0, 3000, 5, 6, 20, 0]
  - [31, 3.1838956731370116, 0.03183918842313013, 0.3167935963054331, 0, 3100, 8, 6, 20, 0]
  - [32, 3.1838956731370116, 0.0318389567313711, 0.31679361958294555, 0, 3200, 10, 6, 20, 0]
  - [33, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3300, 4, 6, 20, 0]
  - [34, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3400, 4, 6, 20, 0]
  - [35, 3.1838956731370116, 0.03183895673137327, 0.3167936195829451, 0, 3500, 7, 6, 20, 0]
  - [36, 3.1838956731370116, 0.03213711324534421, 0.31677754380186685, 0, 3600, 9, 6, 20, 0]
  - [37, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3700, 4, 6, 20, 0]
  - [38, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3800, 8, 6, 20, 0]
  - [39, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3900, 6, 6, 20, 0]
  - [40, 3.1838956731370116, 0.03183897333751006, 0.3167936179140079, 0, 4000, 3, 6, 20, 0]
  - [41, 3.1838956731370116, 0.03183895673186749, 0.31679361958289626, 0, 4100, 6, 6, 20, 0]
  - [42, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4200, 4, 6, 20, 0]
  - [43, 3.1838956731370116, 0.03183911118032175, 0.3167936040639669, 0, 4300, 7, 6, 20, 0]
  - [44, 3.1838956731370116, 0.03183895673137017, 0.3167936195829458, 0, 4400, 5, 6, 20, 0]
  - [45, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4500, 6, 6, 20, 0]
  - [46, 3.1838956731370116, 0.031895344723625325, 0.3167884152103303, 0, 4600, 3, 6, 20.01, 0.01]
  - [47, 3.1838956731370116, 0.031838956731835164, 0.31679361958289715, 0, 4700, 7, 6, 20, 0]
  - [48, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4800, 5, 6, 20, 0]
  - [49, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4900, 6, 6, 20, 0]
  - [50, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5000, 6, 6, 20, 0]
  - [51, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5100, 6, 6, 20, 0]
  - [52, 3.1838956731370116, 0.03183938644961623, 0.3167935764234861, 0, 5200, 3, 6, 20, 0]
  - [53, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5300, 1, 6, 20, 0]
  - [54, 3.1838956731370116, 0.03183895673137307, 0.3167936195829451, 0, 5400, 1, 6, 20, 0]
  - [55, 3.1838956731370116, 0.031838956731370154, 0.3167936195829458, 0, 5500, 2, 6, 20, 0]
  - [56, 3.1838956731370116, 0.03898102310931661, 0.32396352124951994, 0, 5600, 2, 6, 20, 0]
  - [57, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5700, 3, 6, 20, 0]
# checksum fnv1a64 ee7487a8ec995bfc
