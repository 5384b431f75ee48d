taugait_checkpoint: 1
generation: 25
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

rng: 16661057137286143868 1004980942509263815 364850454980993706 1309033590059982534 2190789980711923700 17550094127836980054 493453714808720936 13277794391965618102 10791455039538203599 7451106978159688026 7625517091532563780 16293417114955234716 5134771773785390875 639273870893903109 17340856587794967912 5220007845762885539 3957347334117562694 7872426368645825298 16363298371700609182 499470994152123211 15467655506935690946 16659985554309218625 16613780626588114361 4626911401078172492 9076940217309972638 4489644970897728546 5422276602247766054 13789920119872114434 9224616927382155077 11851633190714940951 14391990119541968940 219528623462015904 5538835694965040375 9026584161361205705 9092610666346803762 5310794494188804886 8631331349213957962 16704171377862797084 1852889576258625326 4730651320109158710 13491497757211893931 4273656527807682672 17194547370942449493 15616909754553036675 3983461657803274253 12371715775205505299 7698614178550210477 4413681952037801923 285553849835146944 15009854833317972683 9314659286831358548 8008187251318310777 4018863908163685140 5415143898458541537 16003241791671123145 9950270013893482776 11848336406720159357 3373075470453812993 13590572216629484771 2718450990213805381 17065328181846149226 15129736098917400751 13164560729335904085 17610103876297387293 10326548552570536407 13702326787130364385 3154381350511845602 3527943369971527275 17252611105161531552 15814530012676099303 15629078407191943573 15114835469619457280 8916690337249952362 9235561261050149 10632596807168027122 10016876833725782202 1689071372766108174 4460311161912663243 12502721202882503821 7524447478067743313 8129986590738651863 7573695526335325527 3104168209935382692 16339001199793656822 785528150224796952 17649764446120463050 3772211318123794093 745961283776551697 5085709285972115328 2309906739298644522 4091758916435376642 10996064459921448031 2041895339523762615 3185630642949678661 13876457000168546114 2034948282786468134 2980615937607060044 14394893668284037392 2127776131900375639 11358941176713480968 7988149974985524114 1130359606321399175 962148759682712832 2578677455792086453 10632625914013553323 15937180807053660018 14590167950126093849 10386106862353923051 4078165181526836657 6881187410159869816 4753512239842829612 9880674597409674344 16895673262735502674 17852430976993432669 10495315730618938685 11275462273309219389 4553605410680035690 3374776106087509772 17226209383097622558 6650676251168844257 1450990853646164727 4672326406893328377 13495373015487988343 11819713157228218215 13880292413884796027 1069978913887122962 9234065281167324962 7390411577669793568 15521694190469792165 14481447604298702987 945843238766377409 7626670137932913708 1022649345993883653 6078551516477976434 16599312673412577036 1590160377856385641 552447692873742081 6915232042399465767 11046499925593746229 2501216423465860466 1430149725053181186 16909955528167441766 967756704000872413 4038454366089350600 8958225227281561716 8921283167751421371 398148631228749604 13867667291096729043 12250283551185302822 1878437082610966935 16036139664967124575 8368621553285201381 5072461473107741434 2238312856822242721 14663659983673801934 12601567207007925321 877253942472067840 11866856670135481224 17919160651892051883 5556007879571607456 3147498456150967625 2704386436155842336 18221367560665532540 14518329012832701314 12732911853594134178 5615233343130659610 6842282366591946530 1023026814515453456 9045382609104483899 4419080031197700109 15753167146613594537 6326578961535828121 10763475683109559586 1591092054903310846 16829016066294822118 13825687544264434244 10923508828731976592 2016345178347008428 3028155422629967056 1270548034073842389 4453971544901260974 9689332824707443061 8141351365146176604 6535130238719402364 13874167282939015746 9394156475873771671 1994558947482737007 16622132065899274220 5060041048600551138 2474326321012097197 16821793249787869657 8454948174758270935 16935642671873921707 13279435597460029395 6036950032332110933 8302092177396679169 3138810605873114641 4669729125907572162 5041685247500443855 12840692271501973470 18373143444598829339 12740409555321324945 9757493182804795477 18000292868098853609 14476967682631105672 10836987994196025396 9483985255891816168 4473929528767038665 6362424463060417080 5875347579276406854 7477458732723460603 2878496562820698240 4318543281513013365 14755815420189181311 1480036737556493954 17861244103253785988 4135994761025213684 7937128363073025957 9621124829901285472 11081493074200397591 2631392687123281742 8932150383309119953 2591448707153836094 2783597750866254378 4516880858142242083 17193997016850749977 15099788123006448574 213808321382252993 5133794794536749084 17447307700515889352 3136333537003806675 101267545780598554 8724511288015609062 9609511283989787570 4253059484709941822 2631558527532046724 14630365113337109034 1845213411942660928 11044063942538686963 17025858040906246343 14512575483447303744 11110258605162475582 4080337131578067241 4678796378614086401 11086599265711485610 14735560742423128971 4759480162788779591 17938445861590607752 14337011334915976204 11028893310388752260 5629835164016735499 7432271449109804419 12611553290104929277 5646238204734324547 9005289550674813035 4897234800401519668 3827143668263396841 6609205032246061266 14232267953948614881 1674578927254981300 14603104756280995664 9967754496782146796 10973174327724274132 8891120081491692569 14861599346741197663 5393320419909909026 10027496451043222191 1992483794850598640 13869767680252286825 16854829757226786533 12767457101424619305 18247493018821188493 13119871895183174957 10393892431740555997 15884861547378411246 11228385726299867060 630067050335851559 17996577774605693078 11301976294339104630 566438359872873458 12107083265123131535 17616449047526143670 17689090787386331258 4610212685500223559 9146945577033069230 15786425237487165795 18034249972979704675 9000182071810226620 4387044864904356498 12723489125475309092 13515859571580746740 689090951440876612 7285541472425155369 683828680952274064 6819759577386312312 16548357042664028876 9588301722471045625 3595588306723955047 442530075333231752 2363167074476120755 5809325729659166166 66956755289535339 6967710427387755152 15325763463280932438 2117145020791408890 8624738495885082489 13078606587398139296 17534476060504823538 15017553439333273538 6391373947426700056 4507509068702809121 13520257097087687671 118
next_genome_id: 2600
next_species_id: 3
threshold: 6
innovations:
  next_node: 8
  next_innovation: 12
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 6, 11]]
  splits: [[1, 6, 7]]
genomes:
  - id: 2500
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2501
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0626752576053495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8842168035825072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0062806085456177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4338084382286937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12171766154697175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2502
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.315741414950097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6591428828356818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3921398661071643, enabled: true}
  - id: 2503
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8381252157025525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2504
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3794399471841796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12251640265755448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.736919961984167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7209197799896843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5343323957106525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0426863121942653, enabled: true}
  - id: 2505
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9382699743674804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.69465238162485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.471559670282005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029067012681538384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2506
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0626752576053495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8842168035825072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2507
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09223512266236368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0979686056419204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.414547044682641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6393882952108619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2508
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37991194279183743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6718302767885767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.019827549187255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2509
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5736535723238148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9692831057159794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7658254009722452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.487093216879303, enabled: true}
  - id: 2510
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6381413578909605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9450470114627657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0328118469032064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9267712184272557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2511
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.954836740812402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12107974161758572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4806713101216051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5741059619082414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026506759606272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2512
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2125613738819194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6106532338273145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22786609957672851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804332991488372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2513
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04600794818771349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.9682327353911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.517153369839756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18899353397859228, enabled: true}
  - id: 2514
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12974073577826095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.700955405708747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2987020417190347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.012664138997621643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2515
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13549662521601172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9421506046886285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8816867355446885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8995128512488106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2788963513863826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32083404204125326, enabled: true}
  - id: 2516
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9995319667014048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9761425744087813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25392098050770145, enabled: true}
  - id: 2517
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1138580511990892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4727224552073988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2822880025868665, enabled: true}
  - id: 2518
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9997421744981712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.962302698005682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2519
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.954836740812402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12107974161758572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3862355124826158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4806713101216051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9344413609224067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2520
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16481032689489583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4727224552073988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2546884596289423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.590183217683832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1125048597669083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2521
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7470799685834812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.755931868949987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7380180626597634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4339402115990728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2630231500388245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6393882952108619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2522
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.843214049646758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1659672584303742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08581616298912498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8842168035825072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8447032614693133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6515912313535444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.520883773782129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2523
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0823360274268348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.083140573339067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.777358635308329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21345963540442686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2524
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.008945927672397727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.424708989665477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6656862265871435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2471110324539443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.044091663703360456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2525
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5873983428216936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2526
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7380180626597634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7824247018434958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1698800882034247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.017684933870967104, enabled: true}
  - id: 2527
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5022080529948418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07819910279560516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5903707025560474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3883189211531686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5488434199351135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2528
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37014092312790975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46203169366147867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3862355124826158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.383093448032792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7825082100721277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2529
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4417407338168198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06428406232302634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4115886538796592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2530
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7388875008239966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3195472197890568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2531
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30913035122253196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8842168035825072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4524761523902934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029067012681538384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2532
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1288977007322853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6662229803690475, enabled: true}
  - id: 2533
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7089220314681561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643900114007557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4578401649542623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.477588761486892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2534
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1259070948182097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08560336709223604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5595522346226636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5725043649417192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2535
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3295783943251487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48872309089304683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3811228056979523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9636091069212114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2536
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21202835375975226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3860009702132463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2102287952196384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7663540821015267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2537
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2503679176605509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5659274042177134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.947737988423674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.256532930284779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.402242508285318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2538
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6592450684103943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2353604243199192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2002360245605569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8797981325266067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.131542947612287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2143844789472662, enabled: true}
  - id: 2539
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9731794832814051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1754105212222042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613895127159135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8487692618279379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773063041177508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2810248817359422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2540
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.733994354384327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0626752576053495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.819162065931116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38458357701358903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2541
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5177121602101835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8381252157025525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5648645325060543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6853900189682602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2542
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3107712838710934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38052017107111014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407313039147128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.947737988423674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2911369607115693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5372112544634622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2543
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5407226041565651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3811228056979523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.876072553686043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.521627889102922, enabled: true}
  - id: 2544
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5194915335159538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.33653773963426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6374711923289813, enabled: true}
  - id: 2545
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2318409320342964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5845784390573181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0029160725676992683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8743457768361325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3511263458332414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7410455394125406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.72335811783724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2546
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7934136470352597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3077338145994533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.351181943191337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.572271489042001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16454936126384695, enabled: true}
  - id: 2547
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5486281602016314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0626752576053495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2387019755220314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9775487903016187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6747685820264593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2548
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.77776818239454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21202835375975226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2549
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05805504591690419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2550
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0626752576053495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9995319667014048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.441980435741542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.022860148751821963, enabled: true}
  - id: 2551
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1138580511990892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17580383816432532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4727224552073988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3819970171131912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41867405203226654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14704389307357985, enabled: true}
  - id: 2552
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02047768848083753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5227173494521202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.684061386854403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22012124938436683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29977220690846296, enabled: true}
  - id: 2553
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4281116626978675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8163186323868351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9995319667014048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9761425744087813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6292548846064738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2554
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.954836740812402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7909243414298945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5741059619082414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6446824883653082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8025577853055812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2555
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4497988649945006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9997421744981712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0328118469032064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2556
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4481171386899676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2059684238801915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9455700079612823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0855583704674416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2557
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0626752576053495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8842428085800912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20493556066302343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6027196990828348, enabled: true}
  - id: 2558
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2326842653883162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8298626759255747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2050859745181135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8743423045069243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.724951484732907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0855583704674416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2559
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3862355124826158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5863548287948928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20224578277070124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2560
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2937727982790115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29434306246181885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2273212497018135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4023488120529819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2561
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.180904678790256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5328577871979852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.700955405708747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2562
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9388259966358503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8831569877620689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.097864228985969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029067012681538384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9593692761795658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2563
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2564
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6202006249491252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5553813479900269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5502832128455353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.754572656521736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2731578792681506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2565
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.845351111301803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.615650304606958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3619963337464729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2566
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2326842653883162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7824247018434958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9032153346229166, enabled: true}
  - id: 2567
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8163186323868351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9995319667014048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9761425744087813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7120441249183537, enabled: true}
  - id: 2568
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6170823844349806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2366659702030027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4959785333294966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12276669179018232, enabled: true}
  - id: 2569
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06542890489129219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5372112544634622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1786034068422841, enabled: true}
  - id: 2570
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6587894770115097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12226651470169558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055488855123462966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2571
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1778652832433238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6852297294673503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.947737988423674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13154717705572752, enabled: true}
  - id: 2572
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.954836740812402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12251640265755448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30946246901302765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.782514258623463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7567050478272304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.027910956597908064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2927081040859957, enabled: true}
  - id: 2573
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21202835375975226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.554985437383047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.909229436958974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6012484404800591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2574
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.406333993205949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052037376893104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.93448520618935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.808079306641476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2210177350264995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2575
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2977187618550445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28800892180559867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2624797960864853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1577594218387363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2576
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2971271287508968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7380180626597634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5210879452838835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2577
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6776110789554695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5744987758419495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.083140573339067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2398299130674983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7255489451776933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9193844236825736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.407562235107391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7173512463234609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.708222020260667, enabled: true}
  - id: 2578
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8247775400076285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2470919124342776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.228728399485744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2579
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.141594681931894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12974073577826095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.700955405708747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2580
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21202835375975226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41581768697349425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.722687938827794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7380180626597634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9245738714932523, enabled: true}
  - id: 2581
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0019169852526950137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9997421744981712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8923576464175781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4090173861776865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.627641162571405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08964192167806845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3574980424356817, enabled: true}
  - id: 2582
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5752414660291791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9308471471890467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5264811201222959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9995319667014048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9761425744087813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6043314839903446, enabled: true}
  - id: 2583
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25387095230909423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10436622106709681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3811228056979523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2584
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9990274898550398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3730134470840045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4727224552073988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.749915808595946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8615905791045688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19160383560658747, enabled: true}
  - id: 2585
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1627578081193145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3862355124826158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.724951484732907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41057618357469716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2586
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1138580511990892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4727224552073988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6456320078568942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.749915808595946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8583188638280526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24058266847172766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2587
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7403631548133798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.755931868949987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6811306007942389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6393882952108619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2588
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4397308010374668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21946010109512393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.700955405708747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9871006266181834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6195802226272646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1586991131514737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2589
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9547590517938206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747106822959739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9079646643011381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7231482382057166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3843222207902954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32083404204125326, enabled: true}
  - id: 2590
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4417721700380038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15405330248933768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3013314432644304, enabled: true}
  - id: 2591
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.954836740812402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6907243044791409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.585764680965217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.801568423969462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.229943068041052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4979118076894267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2592
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2503679176605509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7357342710784547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.947737988423674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.711777524476747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2593
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34292226196943687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6709671736951114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2739831046343135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1870076648037036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19888260668510974, enabled: true}
  - id: 2594
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2326842653883162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3860009702132463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.724951484732907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28307514442673926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32083404204125326, enabled: true}
  - id: 2595
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21202835375975226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9956466081785278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.554985437383047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4273810895643986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3590266130590587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08321194902387147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2596
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5751766145574626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6411627099542871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3891527388044047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.417222149729101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.014601330967255077, enabled: true}
  - id: 2597
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9997421744981712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3860009702132463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4380418155451751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15979069660930684, enabled: true}
  - id: 2598
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8373177580009183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2579051401744434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4806713101216051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5741059619082414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026506759606272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5421729758427222, enabled: true}
  - id: 2599
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4698166785281452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8842168035825072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25553712111610294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7060244994423106, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [2500, 2501, 2502, 2503, 2504, 2505, 2506, 2507, 2508, 2509, 2510, 2511, 2512, 2513, 2514, 2515, 2516, 2517, 2518, 2519, 2520, 2521, 2522, 2523, 2524, 2525, 2526, 2527, 2528, 2529, 2530, 2531, 2532, 2533, 2534, 2535, 2536, 2537, 2538, 2539, 2540, 2541, 2542, 2543, 2544, 2545, 2546, 2547, 2548, 2549, 2550, 2551, 2552, 2553, 2554, 2555, 2556, 2557, 2558, 2559, 2560, 2561, 2562, 2563, 2564, 2565, 2566, 2567, 2568, 2569, 2570, 2571, 2572, 2573, 2574, 2575, 2576, 2577, 2578, 2579, 2580, 2581, 2582, 2583, 2584, 2585, 2586, 2587, 2588, 2589, 2590, 2591, 2592, 2593, 2594, 2595, 2596, 2597, 2598, 2599]
    representative:
      id: 2431
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.05439659290998963, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.844586580628968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9165721970701619, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
history:
  - [0, 0.029542853291831494, 0.0003152500606143466, 0.0029436917120478864, 0, 21, 1, 6, 10, 0]
  - [1, 0.029542853291831494, 0.0006024661696016713, 0.0036197136447162735, 0, 100, 1, 6, 10, 0]
  - [2, 0.12098257106356328, 0.0015461474362544086, 0.012363149420241396, 0, 228, 1, 6, 10, 0]
  - [3, 1.2490754327189613, 0.013700580037825245, 0.12474195885049763, 0, 389, 1, 6, 10, 0]
  - [4, 1.2490754327189613, 0.01250235766618695, 0.12428032379565342, 0, 400, 1, 6, 10, 0]
  - [5, 1.2490754327189613, 0.012500556039078443, 0.12428048921779966, 0, 500, 1, 6, 10, 0]
  - [6, 1.2490754327189613, 0.012982780564554344, 0.12427605715065891, 0, 600, 1, 6, 10, 0]
  - [7, 8.485428297688006, 0.0981518237083308, 0.8520882809085139, 0, 749, 1, 6, 10.01, 0.01]
  - [8, 8.485428297688006, 0.09018730419818585, 0.8453713925005627, 0, 800, 1, 6, 10, 0]
  - [9, 9.451315468066602, 0.18290510347093603, 1.2571597236344354, 0, 901, 1, 6, 10, 0]
  - [10, 9.451315468066602, 0.10797835822511923, 0.9421316606003421, 0, 1000, 2, 6, 10, 0]
  - [11, 9.451315468066602, 0.09606001613047083, 0.9403191034050131, 0, 1100, 1, 6, 10, 0]
  - [12, 9.451315468066602, 0.212249658851507, 1.2747374873896355, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 0.46729371084258764, 1.8469144290256028, 0, 1397, 1, 6, 10, 0]
  - [14, 10, 0.2810603480291063, 1.3537102179839182, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.3225348174056803, 1.2399612798997168, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.5740511970766081, 1.538221004791402, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6138479591637277, 1.7626497029344548, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.6182463021138919, 1.9741020215127638, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.7344352433676852, 1.9942008800638582, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.48807301955192195, 1.6684097740408739, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.5442152668486875, 1.623998002123335, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.8634908373550815, 1.9875209380093948, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5537125614105572, 1.8330781016466344, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.31340076106589015, 1.3450302289695384, 0, 2400, 1, 6, 10, 0]
# checksum fnv1a64 d043b8371aab4b8e
