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

rng: 1196463821332929299 13762368979159322258 1811657871935021519 2303186231765387493 7982975239067715151 17909053796699775919 7751468560812964426 12211690149107602411 15073692529323053161 8048269698849150948 6297476334087999844 12811036977158600168 16005914269002560795 5216224754508690055 11178238880315287048 10369509252376862124 469025181354290876 13707938150727407318 10066445641535306304 4230652148866275806 10641270125954941946 2087696254342031182 2573108643231238607 3349083390565133823 12018335337695525632 15743193277882356467 16158947942693334841 16278911034434257480 14693110748742247788 9100339570223170474 602018019657792141 16256049019222365042 1924894351244243818 13712403487490150072 11384126581042458601 12283712192832157207 16063656573845888724 7894401024242845786 17368466667889594904 1639049583056889160 4381321397112000466 15194053592864701183 12084537158572568528 15191650981135214584 3413039885662308280 9905773099950537734 2842446527180385470 8868979060376651787 17807781410100068693 17694129985635553028 8184254256776615525 1577658789871921339 6312750400481009985 2941843511819597942 14642648611713519734 9902764871472240962 3599259409102844151 15565884304348306352 8124692018440651599 3128553030192959668 17185832571601532188 2316394664429104434 17200930955737146475 7285845476926944325 5678622505196827826 13994513367507373524 8723306792233136663 4186866414207833522 18360303855726288913 13352590182145217225 16646975086619403924 17112450614323398502 15369996005223158997 18108410956135826254 17331004185720848264 6976054819875919563 1319943873759064730 17411554820103639007 12467818479091481319 2374086708771793955 12528419495966786493 4484880040381975085 8554514734902530001 5005090275807214813 9572154326360214734 4892367971951852236 8434575562795259392 5948182886531114667 16821091294704747299 1459309347196830288 1460744751324925366 11246642632509573143 14920255627315547699 16344298042512804786 2716130431091277799 17776508843983577859 8758802835269388444 16944595993966398378 16199903921409161934 7423167287730846439 6234436185032952609 7867165988116017211 11887334955344484143 10611642282409412442 1728747047034191180 9590808511396284107 13628653341725501292 12329314831075392433 10139745339981195684 5585084338769593300 11826658701172749640 10897876135499504269 6942776185931980361 14472095592432801303 10157493285127677339 5515578659268349734 10719882833890739763 14503735216505115617 13566844995875509977 14254680289639035379 5499382041182668025 6495080577546594930 13447686673934050887 7368086123050464166 12077519395329861801 11877248726032748560 13663294361838355376 15800241937570052720 11772641929593819339 12490241878375480054 4243197714462455163 15719255439219168384 6143068590168983623 172081888481375992 10581009632026181570 3460113506746916516 13158332776396151187 14034974490000891485 3325069509762924390 11111751064076968935 14405780130155853147 7467572773364539035 1721441756211248968 2881896773769501609 6255114417143046479 8337656469578817133 7073370636760781465 17588578165714784019 8845686655497943509 5984044428788615077 11026800156962689903 3261421069325810048 9064285554156205897 2130827361828889843 4343625170076614842 8955683875894288806 4654840510826523707 15399982807934481879 12474126908136996277 16080286985271032741 3689181698000175520 10802160523272131722 7628362165350574792 6644637076270677127 1293928369629456938 17156650860529254496 10633093248724837850 12791225160441099460 14373266188943390912 14563884256386390436 11963907865428523890 13280658863063670653 17304804153362612085 15846337015338818437 5321341101505000944 13595232697352155787 14444333033980661992 10840132796071187260 555471469185684227 5473145205318369209 8535620099819612331 13783367712175851643 14642064412785461052 1491613315957466716 7213621844103917159 4513659803155492869 10717288230807707825 9188382795031431594 600641461756872205 1714877754940581168 14919938578899743056 3039503018241105594 10883285648227276726 4739379569223912163 2927133489154776707 6042086554849792976 1924755360241478798 4796960207390945276 3647253395655839800 4075765581232691879 10117125288554320938 12272104107130131089 2195094490950551802 9778810169853577119 17212597147110203170 9729107263066440745 3741406980806057252 14015512992159267321 10557561310101208845 16672362219281659440 16712632918460753114 7859037184958085478 17018464402124394203 5935669660677471705 15398521610522062530 11472432617808546450 16862971015251638182 1326486303613805852 7221829688014083161 8153187010931597245 3594859712521264097 13288218336485786246 11030811193421769329 9141623411327925402 9984228944992941976 13288749193724271299 4280070438881149709 16564293824640316256 10106812834919737364 15723046448458587010 16141782835920156454 17406909657009032014 16416672709743270600 6438259361521413666 3019771690745307105 6007021475220639355 14585404506544452819 3652294841031848563 15748924175228361856 15193838261470648174 3476841948489073256 10319760069270249416 9380839791952609831 4098251269614662760 1966815151789505418 11136055691883988758 15352764912411200355 3775690851691800597 14971502544035364518 13943582999751906459 17961610256558240960 10133436134100078129 2951622742809931320 216815849007543000 10288532127985338878 9956158776311266845 14690780892711537416 12536295121371061681 5572242640842267152 6120797902266672759 17338097145915999414 3199657793618051177 2414311061594931033 15355429408061892400 5810659351918343370 16511274057326334733 2612966440023710404 16785402761810033388 16171705174332145410 15568838351684643089 4684293303757662699 17150391249693241824 12665108121960682707 8960635413119367601 5416169753671185020 9827708246790691010 12337339190076861391 16404953694511848356 9038312520094677686 14620878862184647950 16585791641491129371 14688398618433231201 3855463224073115679 17721610042402336747 14216912836725558109 11922746681427983378 7833966318823658884 13222245733603566250 9834240645479557765 11230115193887653390 16262730899028399034 13649818347877141668 16677173846498902654 14469771655214757102 11376807988339565466 1142872324981250626 13381200045231339776 9773554296823204378 4754272733967147682 10873992154115188528 15364250021547699964 111881283356047603 12657635319015972034 1181378233537761768 11707361851180216336 18071475859689748742 5016303826089408112 1999184558653030709 266536579731478492 17393791427784031620 15416177385733233634 13950116544440341958 273
next_genome_id: 10000
next_species_id: 38
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 6, 10], [1, 5, 9], [2, 5, 8], [3, 6, 7], [4, 5, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.42443085557494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9118168111599125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.910633247017575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2401761672855245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0227212635564684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2259334470154064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5618212587121825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.282524921535621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.405786107660374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8622014077675573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02315153419049265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15310836520857446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7427286178798341, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8677274629657323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8867049304492483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6724563126621264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.146033853405806, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002004767417708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.739545555587937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6910633832904374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4729009160051822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031816457938940335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5101475224586203, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6270631866722268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.910633247017575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8080817604959325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.310291757450501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0385884156947744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2259334470154064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2646946483335713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5503601025857296, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32536408358703844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.881104851312477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6347047786207882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6482893606646476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.282524921535621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5761320505409282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.712282610195681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15310836520857446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0163919710952156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2648331950668297, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4336469329509007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4628720136477782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.282524921535621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5761320505409282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4410590725019348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5652290474165658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6724563126621264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15310836520857446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.226092798236976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7296110036455294, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0504852781281353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6145776661113285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0758171468314086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6477169125649227, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2578716174505406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4173002486915438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913020536864565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5747962089061777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6742752121131677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5228001659765031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.42443085557494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.203123113875667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.739545555587937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2473648262464514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3642355302564686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2401761672855245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.267012142145843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18250332189248603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27338075842076703, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36247437821459827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9069401416363738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1553925364948583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15310836520857446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24823700025227113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.42443085557494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.443646330955341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.324741897957771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6724563126621264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22501449875140622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.451732045013129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3476195412945797, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3122954006663298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2160067553278964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.595820983211377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2578716174505406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04424446699282081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.798390528736824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.375978292653845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.050299303172808285, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7898341623128644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.478790608454901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6472697970168584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12397692208507098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.264710074451828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9034508702705817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8207401591482226, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5421612318665715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.345880779888723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8194539234685916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9351577635706436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.970461180417776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4023634077212495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6384788976414416, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.035794863116219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.363886220661053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8326562100019137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18250332189248603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4220071142993784, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1819600902279817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.122915163490572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6731469362823255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6742752121131677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5228001659765031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7061027591070768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.048405429923437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7504667934533935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47964839841988893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5724235599982475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6568467782509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.110948362047549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9608662725002574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.02033932658783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07493878975192447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.107759536629575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5161220077680517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6379455225380097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.075348036091484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5906300638213304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2042759406260397, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.677804902569861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6984489956440085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7390700429609187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.113569211134267, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5639391565173253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8503682360684319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8718436914999401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.06548965356125, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8445804833639035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.690886241696047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40783046398453077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2481878848590666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.476276662091315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0496968792251202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717358160493581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8445804833639035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4774973217607303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.198354911390405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1819649542878298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3856022971320496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.258158375717919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0795165258513768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.502495063742426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.42145664063012, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1614379653001417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1500153521638794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767043492095189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3415060814454067, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873921930514945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.995921123039794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5820680955781214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5095081843246887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9608662725002574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6984489956440085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3967978817969033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.506111783638335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9103631645963413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5581321023518426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8940663860213984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8642965275722028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37763490384342135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07634439960667216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1571125366656319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.5287570003688495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007098266752954385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.5311005869262075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1447632211398835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.522809107335287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.479704044201127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23878204158542293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6248799814075197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1546294426221744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.124793048303319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.005820627568513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3380217771453906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.334401587923516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6289860390531734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.347180596801538, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6778189995752796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8445804833639035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7903636771832974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0887953639059968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1737267224892753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1447632211398835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1643954864237323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04177729402151148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.638005922943868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566678155548109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5718167474856215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25982920049820124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9608662725002574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.665697181784376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0507027300377154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9543984481046404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11287904557195716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.726792346081817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6984489956440085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5260093941564379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.994816065976567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3148597881102155, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7026042547930952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2402615828381243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5665674416231423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.094598078753947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7414763449720941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23878204158542293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.849395773595096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6864227277428294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2415665212329934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.854244137621807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4905682825386066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.729821160985204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8636629116401496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.482885569151545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6044382612621475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029019572526735704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.174007040283076, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8648867089322851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5596953574661745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5366056267571255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9969120506996083, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8790423679109587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.17765878889219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4979801648163904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7390700429609187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767043492095189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7789096056284452, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0201032001466932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1379567390652685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7788287935427105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9349232225660098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1914718663419444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6474950249303237, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.797630127009316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.583803078205007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.137244413996799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1197677028277018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.167229562966687, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23878204158542293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6251256500628761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6286718702762872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.113683388896544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.203912636104088, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7536160211203242, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6054851229822185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.730622021417069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5581321023518426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.690194785331646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31617478788604114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3362522573289124, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5366881664968111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28476199721443685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5081342472773229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9610801885775277, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4626726429466982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1760559066242706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9490159108432072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0305315906570274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.617219715446872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7123325099500994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7461796528931512, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.822481510514714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.419084286832617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4940372570401999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698771882950541, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6675697945937158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5554643898915015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.912544506927837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2862294349640413, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22178762443583744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4425436877108813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5822476219770794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8790423679109587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2847297798189339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.458203591850588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767043492095189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7789096056284452, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1190410840970953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.05734831080895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24126306495981684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6028997695820122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6984489956440085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7390700429609187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767043492095189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7789096056284452, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5581321023518426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7390700429609187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0938897121664666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.29948052704441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1142068129578067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0305315906570274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.194600474431527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6842063277999916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1586945203152716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7598855126950282, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8262622122936217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.121711220527748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1747855425593146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.790617447000887, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.801477716654138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0305315906570274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6559300947865798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08249118184195503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23878204158542293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.48207686352335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5361246964558304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.651229525725732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4957687140026783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5246681673768974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9794956114049604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8947185753268623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4741685814189104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27056656872057605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.476502989862136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12995329170038683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.765046468183109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.168206059231112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.243899557259927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.420168737383556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.068537611428454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1189877205550033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2441908166998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767043492095189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7789096056284452, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5104453598493444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2211244156922567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5773877252007054, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2423702743917885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7271792097773744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2884506672109806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0123684172209624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6427131203248986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.005820627568513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6574386259551825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.261650809302418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.779396841795126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9946220853802707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1989836459167131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.032612513519048925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2083519204933135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48209710375528614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17502055085692014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0305315906570274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2480583230188327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.651877234048342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.258158375717919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5581321023518426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8642965275722028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.871611877354046, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1655097796567375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8790423679109587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7918957937626435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550741833846114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3487881119645264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.498940865475927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767043492095189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.537917979687202, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.873935760489248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9608662725002574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7510514521274554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8605156364840998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4684598450817934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.621388661279175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.416096914766447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7891023445971979, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15155830021600758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6978099590657272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.992447769338674, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5389831828800296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3119555662499347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.827481643184947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7553009560172337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1747855425593146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23878204158542293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9771743101638032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9910, 9911, 9912, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9926, 9934, 9945, 9949, 9950, 9957, 9965, 9970, 9976, 9977, 9981, 9986, 9988, 9996]
    representative:
      id: 9891
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.24890307446375054, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.805378482072592, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1240275886984805, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.10857696400466882, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.0562260363450147, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6397847003223116, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1071088185367144, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.45446585083660823, enabled: true}
  - id: 33
    best_fitness: 10
    last_improved: 96
    created: 96
    members: [9927, 9928, 9929, 9930, 9931, 9932, 9933, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9946, 9947, 9948, 9951, 9952, 9953, 9954, 9955, 9956, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9966, 9967, 9968, 9969, 9971, 9972, 9973, 9974, 9975, 9978, 9979, 9980, 9982, 9983, 9984, 9985, 9987, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9997, 9998, 9999]
    representative:
      id: 9825
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.23878204158542293, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3734014121332436, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6130678622489887, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9264166985352139, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 36
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9909]
    representative:
      id: 9909
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4336469329509007, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4628720136477782, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.282524921535621, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5761320505409282, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.4410590725019348, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5652290474165658, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6724563126621264, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15310836520857446, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.226092798236976, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7296110036455294, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9913, 9925]
    representative:
      id: 9913
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 486
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39150461198365466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03147790443080489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.190971193847958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4129621743466684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9653968368409522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37774712277746114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7882326497771326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36619259133046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.152391825979491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18866619387230932, enabled: true}
history:
  - [0, 1.3537014474453572e-27, 1.3537014474453573e-29, 1.3469159338011757e-28, 0, 59, 1, 6, 10, 0]
  - [1, 5.044466217030948, 0.08630984563591702, 0.6129014139289763, 0, 171, 1, 6, 10, 0]
  - [2, 8.375803246125079, 0.2803675830220639, 1.0836837275142877, 0, 285, 1, 6, 10, 0]
  - [3, 8.427146458830224, 0.633863833355273, 1.7777806014585114, 0, 367, 1, 6, 10, 0]
  - [4, 10, 1.2732252644503017, 2.067046758380429, 0, 486, 1, 6, 10, 0]
  - [5, 10, 1.588958069391679, 2.3069689849589796, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.6932516185089839, 2.303506876495741, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9235767656032536, 2.6793604461859135, 0, 700, 2, 6, 10, 0]
  - [8, 10, 1.9908939426693741, 2.4984982034054712, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.9432438523033275, 2.6333449530389474, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1513109636469423, 2.5324887063575456, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.398283473143925, 2.6079978966924013, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 10, 2.74579543148531, 2.9261491436468754, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 2.622768393137651, 2.7938374924644687, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 10, 2.9861352323834223, 3.124853956185438, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 2.4122893493413486, 2.7724183644413247, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.3767416766836873, 2.7813454515399254, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.340722984671172, 2.9338412744262303, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 1.6147546876599583, 2.185561431876058, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 1.8985117305610033, 2.4521266219116105, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.2283130001332765, 2.8930059136362765, 0, 2000, 3, 6, 10, 0]
  - [21, 10, 2.435702466090728, 2.617756422416873, 0, 2100, 4, 6, 10, 0]
  - [22, 10, 2.134185027384648, 2.49033028136884, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.1289741107850495, 2.7049248629998828, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.675072871948357, 2.1161249027735973, 0, 2400, 2, 6, 10.01, 0.01]
  - [25, 10, 1.4561804334897934, 2.0321531081133233, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 1.8089700472946815, 2.1522998266818645, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 1.9587696119514848, 2.2793973150168876, 0, 2700, 2, 6, 10.01, 0.01]
  - [28, 10, 2.0429669829762473, 2.3631169819415883, 0, 2800, 3, 6, 9.96, 0.02]
  - [29, 10, 2.5913261216923753, 2.662466403878153, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 2.890886511208261, 3.1739718748645442, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 1.784916860903089, 2.6107194942722787, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.440781774931281, 2.655252370078114, 0, 3200, 3, 6, 10, 0]
  - [33, 10, 2.948457074719366, 3.044038353381534, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.372813888686361, 2.530680577060663, 0, 3400, 3, 6, 10.01, 0.01]
  - [35, 10, 2.7688862012032165, 2.793567118125304, 0, 3523, 3, 6, 10, 0]
  - [36, 10, 2.607300647005476, 3.013301554516118, 0, 3633, 2, 6, 10, 0]
  - [37, 10, 2.4179782874463367, 2.8357350507040104, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 2.3390924540727065, 2.647596667578486, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.4223721296696903, 2.954596912253438, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.2130524641084284, 2.8887601675318706, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 2.620897361119576, 3.18747099398162, 0, 4100, 1, 6, 10.01, 0.01]
  - [42, 10, 2.728296712055523, 3.4062495630816723, 0, 4200, 1, 6, 10.01, 0.04]
  - [43, 10, 2.416495863638322, 2.9191138172483737, 0, 4300, 1, 6, 9.82, 0.01]
  - [44, 10, 2.5041108760520525, 3.1073801432908406, 0, 4400, 1, 6, 9.78, 0]
  - [45, 10, 2.3990826281564925, 2.9283015957897316, 0, 4500, 1, 6, 9.77, 0]
  - [46, 10, 2.5661443610409957, 2.9223167139055164, 0, 4600, 1, 6, 9.71, 0]
  - [47, 10, 2.623743592019588, 3.0837046673868937, 0, 4700, 1, 6, 9.5, 0]
  - [48, 10, 2.011167591023977, 2.4423344462638426, 0, 4800, 1, 6, 9.53, 0]
  - [49, 10, 1.7439114581869766, 2.460892258464987, 0, 4900, 1, 6, 9.72, 0.01]
  - [50, 10, 2.653236515378215, 2.9183483065928466, 0, 5000, 2, 6, 9.73, 0]
  - [51, 10, 2.490389337805065, 2.9594674001412966, 0, 5100, 1, 6, 9.82, 0]
  - [52, 10, 2.874554717103054, 2.8873289896635224, 0, 5200, 1, 6, 9.91, 0.01]
  - [53, 10, 2.31627864782669, 2.8351583434489425, 0, 5300, 1, 6, 9.8, 0]
  - [54, 10, 2.1105413504697954, 2.4068464692108855, 0, 5400, 2, 6, 9.94, 0]
  - [55, 10, 2.3576320294975996, 2.5772769376341116, 0, 5500, 2, 6, 9.92, 0]
  - [56, 10, 2.5687026147719894, 2.7961298137121644, 0, 5600, 2, 6, 9.97, 0]
  - [57, 10, 2.475903888155327, 2.8506949952127236, 0, 5700, 3, 6, 10, 0]
  - [58, 10, 3.301919099289301, 3.2163895979744583, 0, 5800, 4, 6, 10.01, 0.01]
  - [59, 10, 2.5920418366023976, 3.0231416063673073, 0, 5900, 4, 6, 10, 0]
  - [60, 10, 2.7856190413268616, 2.9650974521814155, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 2.8324941707122964, 3.0541911154785524, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 3.216119533081482, 3.4473883881941023, 0, 6200, 3, 6, 10.01, 0.01]
  - [63, 10, 3.108726909127751, 3.35254967067847, 0, 6300, 4, 6, 10, 0]
  - [64, 10, 2.6027195091173088, 3.28550892907768, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.5227526409510945, 3.0986187158510448, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 3.371569389491918, 3.180212789376146, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 2.468026399028454, 3.081395256812, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 3.462325166900949, 3.65309683817836, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 3.4491652354041973, 3.773868306975267, 0, 6900, 2, 6, 10.01, 0.01]
  - [70, 10, 3.1189078105067365, 3.2185670212012334, 0, 7000, 3, 6, 10, 0]
  - [71, 10, 1.8999254182699334, 2.8713922319692187, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 2.488204546604404, 3.055189585391426, 0, 7200, 4, 6, 10, 0]
  - [73, 10, 3.284974950911597, 3.093006125473992, 0, 7300, 3, 6, 10, 0]
  - [74, 10, 2.90776187202473, 3.4897738138208725, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 3.084316813349368, 3.7926689960232776, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 2.7380530703448147, 3.8802422409337787, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 3.5262975829245744, 3.962677416137874, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 3.1337368359279396, 3.8932698025215653, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 3.2266670457253457, 3.6017604822709117, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 2.7692899183149997, 3.5195634935415523, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 4.296443149522698, 3.7840165465482385, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 3.921756376411923, 3.8408161586980625, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 2.943355906927086, 3.643271457050919, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 3.387694856105527, 3.6307946504022874, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 2.7168219854535356, 3.4775918099130023, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 3.001374867821591, 3.6022003571322143, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 3.1324286582040117, 3.453523369403428, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 3.2705945407947583, 3.6461857350965565, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 4.191662241204337, 4.269734774378899, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 4.745543257741848, 4.269624649734173, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 4.299195453712835, 3.9905377865828338, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 3.8517234255679638, 4.003903233726795, 0, 9200, 4, 6, 10, 0]
  - [93, 10, 3.576010548573381, 3.769594330621441, 0, 9300, 4, 6, 10, 0]
  - [94, 10, 4.078972908154625, 4.0357559211929095, 0, 9400, 4, 6, 10, 0]
  - [95, 10, 3.8263677510795016, 4.153819917607529, 0, 9500, 3, 6, 10, 0]
  - [96, 10, 3.808431697549999, 4.205477690511504, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 5.261062096471046, 4.4027231804330365, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 2.9173004575012835, 3.899430110054204, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 f165af393e8e6c42
