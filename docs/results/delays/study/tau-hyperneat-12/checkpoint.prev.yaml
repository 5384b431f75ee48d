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

rng: 8747585827084243487 8740852798562435968 16054371527496525311 7401960348810825629 9540892995384367959 15224814970334464483 2179597048815427420 15129648134751977394 7316922861078171124 4089765731838257759 13773491965342316132 16736052497144976583 11971211335721422525 13501433161338475860 3220578787576109049 12467428319787445022 9972511706123740712 692686480953447793 4492696954982523208 1274534974557412105 4484941632746551277 7453465440913932147 15015236301838690211 11238520287614945703 6866020664186272869 13175540876635914391 1638218057921900731 15171219521947410835 15258718340161376924 11311740573969370867 17366718198342787933 8754255847480971104 1707097456939783547 1095069067628577720 719765524212257745 18181063768501453796 6530593540703222576 17714292011482303745 13562077527210712663 13209460381916836142 17265695252752875892 7623636019490479299 17122016522262133447 11275965323686331208 11787751925516740876 3724057940150889992 10894309344422613721 13610343365531589927 16888533073269610513 14520134495544972002 17858784466913258438 4652050237400433662 11031520480795649201 13230360537236020971 8254978100812014967 7135403160958822103 12796264688849109652 4297888668490104022 17839948365587641215 13335885693669866722 8273065777221455337 15813065127234451689 5641647216776904075 10932230291451452088 1129701821518732322 17576777045725404103 5685805688432016014 4359115935582542290 2108944820598827883 7518847605010608987 15957275486821501467 1409868236742331660 10179826826606993995 18201377528125840947 18435530839759050704 8146211197473919677 2651834537345654690 13890721160408698361 6899906277442008497 4733706188801373640 8808407465342299175 13760990203369224688 17780080940943124821 7954493752815841469 13723597764972533732 8853648379991621735 984603966120083104 5341123410116613432 110047316531969216 17768369596359826062 8452559971824768847 4745579034221363086 9418582639680766535 3861394525854404625 15182214685580472045 15696022116105246972 2455453293276969858 12434645471889113464 9672351394311668663 8950443978326857161 16716996726676856779 2293230628944315280 12152299059346933369 11855635150938113876 15701988451578366191 4558773000102423422 14134953395285326847 11272909775393565576 15487844542441467789 11162136062265926382 9433674183597403226 2127677130903202362 14799152961760695928 18190985540219543238 8568039936732770209 15408736565872831417 13335374371334991251 13233551430569062158 2343583678534653183 979248112790551798 8261543990526947443 9183386334624818738 3592773504706151287 5348673248824807848 13581708035574754880 418307122815341207 4092490237192894850 18074848523291887447 6958179638188422528 3443205089795803154 12583596531105190632 14896513152113033324 12700223857791035079 11494946841213630232 5307666649791118606 9802535224046151596 11646800202477432612 5426094016623010905 8873137608547922749 5366026883487673798 803336396101536476 5758535132281334381 4545214841035707418 5555090584618590244 14011476641997715333 17485469551806300948 6135365964546307118 2046743219928052061 1053011684297593388 7809625068202888822 1644940680840494944 3792129277117009281 6008572975054145311 3600835376703065304 9637367231116404354 6958221307668345733 16373969826197238007 15915224731357793636 4316278971307033979 5399504840705557058 14929347571769371336 17863988012659849066 11423614507631466852 9426516970215991500 5152260882453374587 6631664024259743757 14215853914063455291 16941184787393504841 6411349752930452445 8641257428442122577 2890695004812432315 7256935257634922887 16119565245126941676 12203238930893522592 9908195399643959851 14885451180321932269 16604159426085792899 10525989604066309012 3338227377064569740 8738629229818323046 2133539775428025100 12146616847968436462 7819234828701259899 12036426246767028003 10935226161211069769 14772485845827193020 15828565637358351285 5141768417510718344 15069204457574923014 2676792020266550064 3243707691819135234 761562692239180708 11581510016836952817 952225569535863676 9486626864925549994 13270426340521241015 6346274800960576111 5898498121566375893 26185529581152934 4021396992675719643 11706085853261553192 1586849877278052294 2390824602839922765 7984746783733111216 11195743431071107079 15718595617522509878 11712603365325020694 15712375713610527245 16059869543168144444 11184717095428364072 8161034799700077724 7762914550870837695 2924259699779329535 6294858910819174565 15676518103229768700 8430023908227710714 9311429920017428828 8548979392431339429 5345957911921477696 2323923948684253919 1296584089139943865 9804612024523738752 11229919634354762285 3743987101887073511 14141564866178952693 9955008157735017412 12251653560362748856 7318716909062417605 13062810710839769558 2939244276594963487 14827401926009091687 12886592971469053932 1400238430651664649 7903147759507928888 4371925035481724509 10339003498913393883 6823556802618416812 5993033652819221902 14700396482780050311 1680137795900240603 5040290043590593069 10092527040865524264 3790361591331002678 8500038488681032812 17097445662872344214 3705622759274598579 4389211313795353403 1544173597726240050 2779783353006309934 12584420403407022599 17856306230528794701 2861410874777935467 1680589457065600991 864452088198805654 7054365913978824891 15490908175651764835 625364540219351063 15058185626150526365 11137096438452333330 3179609178929289438 3632330391235617880 4406250005592735948 14829143660294227374 11504499081613901965 14020068162686713255 17762767587784657295 12409129243096186959 5063795112993975503 4578896302053359711 938346290900982985 6486645178026325193 1816372148214656583 3871676817316869707 8373451348176637966 14712973362276425889 9105654910229597163 14871934398553214365 14951827934039427415 2120980436031203655 13313937995420056897 1798416597479202033 11759674713426916158 9976857844245365675 16700586123216647121 7891276508739687194 1749416734198918174 5187394119479313137 8226451436906165582 4573476482938913588 1425807670135706518 4028380363886725140 2807703546536708588 16961725291811842647 14070247589751931508 6638568905210685180 10267538626695001161 2861874856791918625 4791504750813363696 12505364791960187637 15171628097381048071 14322961074555297061 8881406310894130082 6207577130306226469 17387340903576595653 16042378291271091824 2138537460809271238 14739224593786288476 13064792328465272578 4654181912939699852 13221255269072702631 9573796488444819849 11889761010338931555 153
next_genome_id: 10000
next_species_id: 159
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [9, 7, 21], [10, 7, 23], [11, 8, 25], [12, 6, 27], [13, 7, 29], [14, 6, 31]]
  splits: [[1, 7, 10], [1, 8, 11], [2, 7, 13], [3, 6, 12], [3, 7, 9], [4, 6, 14]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.855376220049793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05193727245140933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42820770294662225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8403150513714013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5484611891743583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20876103418362568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0456892937599955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7196246535271641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9023183291301633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.95770809993992, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0474211072996984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719559136491995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.177166510858159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9318658924978096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1035109520720257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5090646770805716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6366521115664001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14015946995231038, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6849205548022281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6955016559257956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6814297801253009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2400773209192335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5975930384590804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1035109520720257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4601248713980215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7839737726139514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19450686177477655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7566653919519506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.141613815722283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.12175486761364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5112741846901645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0799333658886276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20268221934198571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1035109520720257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2514676371415043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0965668632784733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8461302644552413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8922907596999952, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7003767669551207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.267966944848796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719559136491995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35646379300979847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7854973346097962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3662231339683738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20876103418362568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14539722640111685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3528601136916143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05193727245140933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1682831020084254, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01982324767967447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5274534906067176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1440873658359039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.91253135770594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.855376220049793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4526913564811651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7447906287783246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.67002622708874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4198137317472728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3507184604879652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.855376220049793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3676879078552446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3084826455633418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8050424711777472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7069727658420257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4201209146045126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6972711484735592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2243177794099775, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4568302644362772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3172085807717107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5597467599308366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6398103606639758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20268221934198571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.563495079175398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12491656563670195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5186735730454762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8728040476588814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.404523896466876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6631396686466586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9792268020971004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48259832298885896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8930792528391742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44543612861596316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9103617830899257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5828658608412158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4091277370647824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1682831020084254, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6415727944414062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.236864081920541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20268221934198571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7811630157532172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1035109520720257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5484611891743583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3662231339683738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34829239992199035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7196246535271641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1682831020084254, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40457400341002364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06725310715695187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.368412500878995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9635875462874937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9533276687194445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4091277370647824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7824985609057846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6394340007754995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7663436102141246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33243361986710773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.3070976889322115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.986581973815892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0660991079772308, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920168904559333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.044374785022140845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23712421718361726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4767382786714863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.557896418857942, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48128457762291366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5302458985661351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.297262391046767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1035109520720257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39041668610710856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.428121104525124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10677836153336721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18294804048131813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8356796065986218, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7211865060778483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4357421139037747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0751768039163643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7933124205122872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5512317539221405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07577560788164367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.257242652345569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372009420566933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2642430995270042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2160784677266414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8359449261008165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7002439179910837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.021124418943903267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8628438541573632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2766494283186034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1723622115545422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3995900942633621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.248662407843116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31948698120780517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7986173825940043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.435055365057617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2347702320129077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.74469961374088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.049496003142573075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.827843225761763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45660437324737835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.700518136177385, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7698067312336454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6219877994782435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.84326278939581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20574244615366175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6034108056845612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18038423184283614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.106858372111809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6996996008392051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.248662407843116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12324676207565144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.014380768850935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.877191300408889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.018737732460645196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.28826621905357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.512915968618467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.499744023104897, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3503411394191275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07538975362343703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.257242652345569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9026506970686552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8810568445138023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9944562590295767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8035442414595108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03884470504046267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7698067312336454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5231282548700884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6163599278242017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6849041873550249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9958317894708553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48108391806214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08173419058919029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38994941447647125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2919115770347873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.74469961374088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.018737732460645196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1998399978474303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7668940503396031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7995329110097125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5401124053396211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8389798946722604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.279543989497601, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.060381711338111765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2880628508986092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.257242652345569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15922352299273648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5590182641008845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9871095194521899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03884470504046267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6219877994782435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6948069420169759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4620775587337572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.257242652345569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9026506970686552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6578819298788519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27689176301138496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.014380768850935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1873612744818751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3384295191167275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.827843225761763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5199975442157299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.990375318947976, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1676777516336305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26069469664973677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.156187272715375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0282129044027655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13143360924719394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12324676207565144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9357185757601234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1798334130716652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.948610829517994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.74469961374088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.018737732460645196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8435629557951123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10187658632319718, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6082643673511776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6181561389492258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.0119892172789005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09506173542717794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8215177395169893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4350319595199137, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19442540837171782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9910380578001455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.494218727634339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46110777256503027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9140079788322774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9816647158443774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.441945815270993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.512224242788731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3206436692007344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46110777256503027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5834804808071774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5277586516240889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8264463817280903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4889795751335002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3092232871326053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6528544728532895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3512348114361186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.026507029351145267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.001377863723152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.891481401934359, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9609581450419815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.467451574959968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1956391551234182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9232338746781568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.585701614904381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18928500348484856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3340886716835143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1543299964937345, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8475915835599537, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8788113953528032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7830607673493516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.665601960828827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3087776144393541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7732118620816957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.874042584038746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7564735051634406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.340204410068708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31962984254534055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10479100036332958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24764838407199313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.8692512896904283, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8037855157578786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26915132099721245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8377746491694017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8264463817280903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.62824668914753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9406147985450426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2532813778953464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.146772429977102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2651012266675044, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.656820985719345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021225413816374494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5475571237480681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08490691625694008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5374774430699187, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.197529706338639, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.465555592787903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4658077778397999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3500604429905102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.474768243503697, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8737002784897842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0456219011138543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21945008883004508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06814878432646565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.379179930340724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8495511290541139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.50248570345214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.969703709953407, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.106058934849393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46945978270627764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8815618961423213, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43494004694412625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1403700980115885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3144937129542125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19304327003117439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2745976307336944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.177536943764895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7689208994636666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17115490267241573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24764838407199313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6528406781702096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46110777256503027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5475571237480681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.753535595040423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6990861682783728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8037074973594263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15783914764484397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7199392607004849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.018362705126045098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006885659554569545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.183491452721377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.706733537146292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10962578210721718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.420315145952986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39697286901212414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4827522178379064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.108129592255634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4321494385464196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.362414068751491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1742100687936796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1395127201713793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2005118006003348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10308797869406128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2384103862689166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8075390228392978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18911894827280656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1929563468377697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20495109938134837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.061609310573846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5262322585901735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.900840712083474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4521415402937192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1052967102691527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4456242400282722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12590799926668983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08409675858709742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4503952749516047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.578607084695733, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.225109752177256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34449438065678006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08908369103940444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9783471760271498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7621705320248182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0357699001888778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5309300731609696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08061612021815652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.019941970931689812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5294664806832867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3047015206830048, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1887583051114017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1625668036554646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5958708326307096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25849906050327404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31114154758646695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6582193535161345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.634994936946067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3918439252795578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4656904604599121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9045914455561701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3494061317764736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5996355101098261, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.049708997025916794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3437461466311955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.106736866703073, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.002147653240238523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8150051749252198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31512422315599675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.946466483147169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1052967102691527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6032424014650289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.761353833284953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9729959802473667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9259917658451946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6614590555654636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08061612021815652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18176933894368455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0912746890725612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.012613502117744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4503952749516047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.216612681905814, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39213174125859285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.309715304021941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08061612021815652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.7180269490830935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1251495219070637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03212510343055924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3646428585053391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8591631367318957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.012613502117744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4503952749516047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0693872648373008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0804363830178996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1060315773238285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44720269604330287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.012613502117744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2686295131400734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.465945644612367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.739219428046591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2722514431027946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7742638850012102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08061612021815652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14460003394333598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.197363799889465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.012613502117744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5223028128781018, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18273132295096686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1570650021969078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2564764688501252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26177158424849034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.485400896201873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8278684793582975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01684100601819316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039287470436657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.665254341500404, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1661644637346713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8459431197679154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.52668824519676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19676189261450372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09324729588758462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4951634059208394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1437192717645116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6053264699201563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12715565486656588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.958129775214518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2421925802359746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0285316882018452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039287470436657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.099580458933606, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.968488758385891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5632559861038406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2564764688501252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.539672274688977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3595559377211308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7399604618360098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45109786712384314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33618248783043936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8390642471274176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.757907551854095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.3798293680583615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29310644245737416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07044006498614813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11121487428116726, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.373184769399301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4096154189294205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3208347636841151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7479586674591461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.542201598099498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.026413611046554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039287470436657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2564764688501252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.418816470865856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7699517996740635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9952937736177168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8877448557597282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01824050951782652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3559567187236548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2564764688501252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.367991277688923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05647770033642674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.601957726199977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039287470436657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28174783361474676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25394344325556717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3636240156396594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.146230605589265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039287470436657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26857364745998913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.0057434091094795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36851420074053864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09796484015908435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9983999704431175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32360811826716085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.26036167063897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3239712081325743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0558133896342374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.83940815014883, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.436892419097966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9886893102470422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3097195447189964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007210761633168528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598249168465129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8800619231964033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6679519216803175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 9965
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.923414378639784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.10761292989558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1290855363133476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5686211676116557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7369052056062564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5693852610118871, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0443742083266518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0929970523749164, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8025450791292532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5233100278730013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.662993411673451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6797447149354434, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.307231614995415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24578975106115825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.905262917022528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3113890969530329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2037851995336215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7923533307028512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9247705376718557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17635032112498927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.576788438293612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11892840059073784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1601088354266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07710398174019298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.811963412200617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16538839762587315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0012412939410278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7314898420902067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.907662813370993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06642276270401393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8493802657106554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07649814763562518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9386660346547946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1858727491554423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5059875641969781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2410194385925238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1793522352916472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.975356222550103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3128539435225251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7367675903980802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.55837779383993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3301224280845552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.597602809226665, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012137283682247105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.354642242486476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4516071960777733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26180361141645464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12131774227375036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9533512254375913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1945224018553085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2797920977185684, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2759097411743712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.648004186499174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9850106380648257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19751854921401857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.24764741658483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9258444297658323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6087755391321445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25048233077172266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536062255415066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5723419948052253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.097048602356687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1729882928710633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.862532792570621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.423338043154677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5612849272070815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03011977952013878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3797998565127638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.329703614540111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3770036418792873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19784523506750284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.7375099595780155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9645290491280702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17834751543053196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33184053957173293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5850446226573376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.489417085861963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3381734919972417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6681138935594896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3165209665855739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7180054386697385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.47298793200775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.947641678312983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.313583515627571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23478835157920436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5201791576711773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6943473019949482, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.707053573697822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26253263722725706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2721581853997739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1694651647153494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0309770137451997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4108424344359747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04845485105328129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7095770303785089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556784959915342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5462563705195969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.036179272991804345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2192638551430237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8999261499379583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9189176802244388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0181519100117344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.358687343062675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.129850806791581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9959831077938974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1829393599771554, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7234327824317572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6657576745924696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6956780875929532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25590327828811443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24799815616502055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6776815393777575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3761137623255455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004820463647242729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1078800553485103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5697513129563871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8567881508648221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37735659627905643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3155443414098231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18139969274479895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.720642628177761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26395936162100253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5060024666688865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0284949124295595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2673898969043096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22436146902082194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44324646982459515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37019283440812817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8195656769324067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.577830192457446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027951129084341275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3791295593185353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.013925806012204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8020239833820406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09971653385095017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8606177465868279, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32534152242653125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18656057880549104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3162804629551546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.036436196597363635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562234212269434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8415990488745093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.473840007640876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6612361972357902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3050321706560992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0574175035821334, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7006429121734976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1552244425952314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5404031432316468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.168991291915064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.039655987145768234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8582373687992826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2417403759388897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3706622579408442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.363127808310478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0797199090377203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8976289615063839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9288258780341331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6275396905953698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0632765849296646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0555205282642057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.311083012713172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4128274378264006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11569002559859642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5460022105248203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.653079250793157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8722718402119394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3204543490921674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7463245414205211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6767846199723822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6906426908713383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.10944823602943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5219176144461511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7281523574981779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2068627483895176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2513830564841534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.852801242931517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366281368566117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3759741323458526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0146620153316937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07171702329822116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.237529965167793, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8722718402119394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2240428868161306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7463245414205211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6767846199723822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.731643040329164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.037797025932091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5219176144461511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7281523574981779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.080241366217846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2596562925615654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2935936951440683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7189543806905702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3759741323458526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0146620153316937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17218799496246412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6069282450789624, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0111060044050606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2240428868161306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7463245414205211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6767846199723822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.28738019085311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6906426908713383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.10944823602943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12169158607699726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7281523574981779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5447115106672225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2513830564841534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2935936951440683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366281368566117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650897931534556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0146620153316937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07171702329822116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.237529965167793, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8722718402119394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2240428868161306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7463245414205211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6767846199723822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9126348529012973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.10944823602943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5219176144461511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15157831889843043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2153559481031802, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2455120645425186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2513830564841534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5782270282627522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34414270255890034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3759741323458526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04056135237161329, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0146620153316937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.836560228275711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.237529965167793, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8722718402119394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7211125946632824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0845020160758496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6767846199723822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6906426908713383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.700638520734828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.928273342719067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7989645660489761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.080241366217846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2513830564841534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2935936951440683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366281368566117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3759741323458526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0264298880405152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07171702329822116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.237529965167793, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 15
    created: 0
    members: [9900, 9901, 9902, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9815
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9130303208863503, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.013383410864392, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.417234864390517, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.71170998515348, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.855376220049793, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5219176144461511, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.144598774631894, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.19886119323423496, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6587804539872308, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.22845556767081598, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.18993522422936676, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.05193727245140933, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6609890137963332, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 92
    created: 78
    members: [9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925]
    representative:
      id: 9834
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5145112382836069, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.106858372111809, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9858270463327432, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.30927282068009515, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6945210602257856, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.435055365057617, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.014380768850935, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.69740806882086, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.14324283533638854, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.03884470504046267, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.7218457443685, enabled: true}
  - id: 140
    best_fitness: 10
    last_improved: 98
    created: 86
    members: [9926, 9927, 9928, 9929, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939]
    representative:
      id: 9880
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8185951354512604, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6171742431269606, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8221785944230026, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.314775453234823, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.848306017720633, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.18847927240340412, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5219978001660712, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 143
    best_fitness: 9.95292437700286
    last_improved: 94
    created: 88
    members: [9940, 9941, 9942, 9943, 9944, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953]
    representative:
      id: 9845
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 150
    best_fitness: 9.639379537001789
    last_improved: 96
    created: 95
    members: [9930, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994]
    representative:
      id: 9854
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4236929552797867, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2564764688501252, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.013435357578901908, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8571980187772728, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2630530719494422, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.869295033423219, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.30496234926154325, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.370589356775496, enabled: true}
  - id: 153
    best_fitness: 8.191905537411753
    last_improved: 98
    created: 96
    members: [9931]
    representative:
      id: 9853
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9903]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6849205548022281, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.6955016559257956, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6814297801253009, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2400773209192335, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5975930384590804, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.1035109520720257, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4601248713980215, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7839737726139514, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.19450686177477655, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7566653919519506, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9945]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7621705320248182, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0357699001888778, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5309300731609696, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.08061612021815652, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.019941970931689812, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5294664806832867, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3047015206830048, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1887583051114017, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1625668036554646, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1364
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3101545376398219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4902503610673096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19098494302737717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.687335894554549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5156667452650782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5544858997122383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0392498550359934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6424411785310125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6695210814891712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3183872641823453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0983590967015294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6582218145938645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1056316489158158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1652312935898808, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0002051663499059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4253955481759313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9577854339831766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1088670935815517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.357864312647088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4862567430102704, enabled: true}
history:
  - [0, 1.111950440523201, 0.020462128358621184, 0.13107125166112052, 0, 0, 4, 6, 20, 0]
  - [1, 1.111950440523201, 0.02180452034538728, 0.13917854217024853, 0, 100, 6, 6, 20, 0]
  - [2, 1.111950440523201, 0.012334117115853463, 0.11107877529927206, 0, 200, 8, 6, 20, 0]
  - [3, 1.111950440523201, 0.014685510810647968, 0.115258373451591, 0, 300, 7, 6, 20, 0]
  - [4, 1.9862465441964416, 0.09002088080633035, 0.2742126201624303, 0, 499, 4, 6, 20, 0]
  - [5, 2.61031593135159, 0.16059646321315157, 0.46838785498325286, 0, 568, 5, 6, 20, 0]
  - [6, 2.61031593135159, 0.141199520148405, 0.44028610433166715, 0, 606, 2, 6, 20, 0]
  - [7, 4.038927168028807, 0.20110815618821765, 0.6137501888369694, 0, 779, 2, 6, 20.01, 0.01]
  - [8, 6.30457255236813, 0.22062222610691368, 0.9064456333003638, 0, 829, 2, 6, 20.04, 0.04]
  - [9, 6.30457255236813, 0.25856604771775865, 0.9452876925786349, 0, 900, 4, 6, 20, 0.04]
  - [10, 6.30457255236813, 0.2795712374693867, 1.0186639199282437, 0, 1000, 6, 6, 19.99, 0]
  - [11, 6.30457255236813, 0.2224540790488719, 0.8519306065250625, 0, 1100, 5, 6, 20.01, 0.01]
  - [12, 6.30457255236813, 0.2017227823720945, 0.8604650960821492, 0, 1200, 8, 6, 20, 0]
  - [13, 10, 0.3490906646186753, 1.3245518504575766, 0, 1364, 6, 6, 20, 0]
  - [14, 10, 0.3100195342219106, 1.2628852264711865, 0, 1429, 6, 6, 20, 0]
  - [15, 10, 0.6705839284330706, 1.538697061674108, 0, 1513, 4, 6, 20, 0]
  - [16, 10, 0.8554783265075961, 2.028751045685902, 0, 1600, 3, 6, 20, 0]
  - [17, 10, 0.7875869012340463, 2.0757244070336274, 0, 1700, 3, 6, 20, 0]
  - [18, 10, 0.4912385257652829, 1.6432626458384463, 0, 1800, 4, 6, 20.01, 0.01]
  - [19, 10, 0.44084353224425576, 1.7153316295288208, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.569425970983778, 1.951710726764041, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.44604492676753876, 1.5414231924708208, 0, 2100, 5, 6, 20.01, 0.01]
  - [22, 10, 0.35596202245697584, 1.30653030802777, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 0.49249530213685816, 1.8563063116913496, 0, 2341, 7, 6, 20.01, 0.01]
  - [24, 10, 0.270346066506246, 1.246204767753248, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 0.2386512515084577, 1.2680837600040578, 0, 2500, 2, 6, 20, 0]
  - [26, 10, 0.1672343006738673, 1.1673838955026703, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 0.23019901034142692, 1.2553551470999016, 0, 2729, 5, 6, 20, 0]
  - [28, 10, 0.32790605884174423, 1.538783071150716, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 0.21048267480673374, 1.1753780222864838, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 0.5729026216256924, 1.9219924824059298, 0, 3029, 6, 6, 20, 0]
  - [31, 10, 0.7977403176300782, 2.230240443899369, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 0.7733300502905383, 2.153948571961692, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 0.6008779977020562, 1.83120933876203, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 0.7852848871415887, 1.9755328427898577, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 0.764342283351229, 2.1730559061483796, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 0.9393605771104623, 2.3901242465221304, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.454087864076712, 2.952904128496635, 0, 3700, 5, 6, 20.01, 0.01]
  - [38, 10, 0.994004800404584, 2.4619294689454634, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0666574368166288, 2.483889780725036, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 0.7808881143790036, 2.1621953017488176, 0, 4000, 4, 6, 20, 0]
  - [41, 10, 0.7304621874417303, 1.8420131451748663, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 0.719802689855092, 2.2226803520834206, 0, 4200, 11, 6, 20, 0]
  - [43, 10, 0.6451084376519693, 2.0169031417278247, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.100631024134641, 2.5129761747274584, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 0.6539616391717732, 2.0024142217127903, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 0.6927700600781721, 2.1806592245823313, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 0.6911596728286058, 2.107656134966922, 0, 4700, 6, 6, 20.01, 0.01]
  - [48, 10, 0.9875736716580177, 2.42566832760227, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 0.8238150581827329, 2.3645669583490494, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 0.6380579693473974, 1.9963537702368959, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 0.5837095650045359, 2.0009272192737826, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 0.469717457530375, 1.8898131906892528, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 0.82672878105723, 2.3333389544447143, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 0.9486728171672025, 2.265907953965863, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 0.8826456880523708, 2.409154684835414, 0, 5500, 3, 6, 20, 0]
  - [56, 10, 1.0487682220938328, 2.507597943891369, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 0.5546158079476858, 1.8129317069027158, 0, 5700, 3, 6, 20, 0]
  - [58, 10, 0.7835870401341896, 2.2775001100908217, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 0.9156577318782338, 2.3584894344306515, 0, 5900, 5, 6, 20, 0]
  - [60, 10, 0.7040260310921512, 2.132328176804993, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 0.9705516670651722, 2.6371527849514784, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 0.8829988665360347, 2.234584464763513, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 0.6484107579841916, 2.0147372547587623, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.0112306166531235, 2.2469184430412175, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 0.9886564406598376, 2.432958156342775, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 0.8778407617631383, 2.3768805514989078, 0, 6600, 5, 6, 20, 0]
  - [67, 10, 1.3427117597258664, 2.804510246855613, 0, 6700, 6, 6, 20, 0]
  - [68, 10, 1.2770967658940862, 2.9196770028042454, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 1.1039428467212795, 2.6967709397402837, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 0.820884835490776, 2.1019645209848474, 0, 7000, 3, 6, 20, 0]
  - [71, 10, 0.9868970261492126, 2.256789389055201, 0, 7100, 6, 6, 20, 0]
  - [72, 10, 0.8887321254268116, 1.923167119407049, 0, 7200, 5, 6, 20, 0]
  - [73, 10, 0.9344125154048528, 2.2105870986086127, 0, 7300, 4, 6, 20.01, 0.01]
  - [74, 10, 0.6398807578629403, 1.7876111025118848, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 0.5214751951897721, 1.542114123856857, 0, 7500, 5, 6, 20, 0]
  - [76, 10, 0.694151845278412, 1.9761997858102636, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 0.9190335492695919, 2.3967100538634325, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 0.6795987689767137, 2.1297820942109955, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.5160133902319601, 1.5542716564526393, 0, 7900, 5, 6, 20, 0]
  - [80, 10, 0.8580406355306494, 1.9665313300741576, 0, 8000, 3, 6, 20.01, 0.01]
  - [81, 10, 0.741204254568387, 1.9764708990483952, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 0.5662298682338511, 1.6472762501790341, 0, 8200, 3, 6, 20, 0]
  - [83, 10, 0.5254401218692789, 1.677884668699836, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 0.5524895642838781, 1.7123141152257457, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 0.6618564956635403, 1.7754161265803508, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 0.690228165933504, 1.878672400240466, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 0.5743992333566812, 1.7030075726075309, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 0.7002151297410824, 1.6988902376238613, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.9640782195800119, 2.4346716212908626, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 0.8786308861639615, 2.297560100433425, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.483501079443827, 2.747389527615982, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.5411824681206057, 2.8934579770403177, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.3885615815769092, 2.9832882539105934, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 1.2194481777255148, 2.8815905188844995, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 0.980199859324645, 2.4167135385954457, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.276177289536243, 2.608549915079649, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 0.9261735557374096, 2.349582046062188, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.8080479627122075, 3.233470102150708, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 0209584babbc0f7d
