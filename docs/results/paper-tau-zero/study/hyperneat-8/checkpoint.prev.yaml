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

rng: 17169401552563739711 12724079412262557010 2045464173471987377 17017473741004621850 17086032207045361602 11817919950679943390 2243718798937327489 6699473199568710856 10016391455901281524 12031645833824732578 9084780305307440153 2356167889094667768 5223709160681970286 3659192450281578473 11849313340576778333 16768614416781293183 12939061128862950819 15446966009885085968 15310233456441535777 13816147721321080385 10558601039592867680 2758275174066194626 15793124532817087999 18354939130996658912 6565405578777126638 17195755198622572066 7150426039984423306 2547909386745222799 4879150814021489271 4381761277628523813 4614355747887784100 10551307218575431006 4827452125632368078 9347029354773806713 5395525229829487253 15836283468345624464 7303976077225626937 17040864574796558460 12429841483054919072 9738116298875700306 11475954195583254979 7869138552734613650 9296026109769025392 5407840150336840977 10034580624152055212 13540343210207579220 6741870950380437091 3690022579042074767 17874203265077497518 11121614428671474470 14979168542356173914 11356906443652209374 997719841380861132 3610027386258951698 8368786679927012939 14942587281090141178 13566340671617194166 7509163057560790742 13495338283840559675 10126638723634334423 11192596149012689023 11728057950222936957 16393674708463461958 16401983027145981788 5291518849836466677 213708682810177617 7083684556982831879 9258028111248528113 16693875326937299713 227123822954626190 15581927192604899416 3957347776179117723 10587127863831129690 12500686854160489231 12390295536572094927 10340866469380074060 7957227174051945455 1704441130551924844 2841254263747890445 2914353060353748562 13096115642459438130 2925845116224941731 8011215255137761336 4301538353731501185 8841242818129841192 10700943363252336778 9420985451781124646 12500883791623871208 889430395403426072 3341329458884752860 10373463300184957744 15788704868958991801 8982854702435776043 10304135055413010866 2925381472629945397 9653824397020647754 11038188791612800175 14510830777360485049 3174504741568904311 4318375284357009380 5201879145107246339 17981114858786082234 3121959460138225026 889964058287137849 12255593392310947203 3819512042028497149 12956628150570677517 11900678293543408666 11669387101601245480 15720351183464350588 11315728446565609211 1705533376807339966 4622848373169455378 13125329743705884590 472925877804995061 4485568611723228240 9203927903355907816 16795470138833894826 1588829156845117830 3543010565460335875 3855079860538901006 7787607821277669267 18191326110022427118 10775329700417528391 7890468387109149317 17641975228637353424 822743123833066284 18339383806353855903 2289447448813569268 7774639624467167737 17776483861888543744 4233746722833277958 7263208210020990760 7548300069999568810 9952334954694873740 15517111136740548702 15983736543003122595 10661903197828302008 11707880621481876875 12334079380788087531 12835338997884837554 14992280987043070655 6394808527492699230 15413227709496743446 10058228355229679109 13932873772051061452 17941388870702567708 2258401431288189896 8783685839480934677 175191646330372221 15210772835594715408 16989915591054316025 12381907952755109183 7689728172257760343 2100237973560164344 6161245431244929910 1015347166766331550 4894719274230210882 10960931594824514657 4848565892040473070 117203729057797193 126858240217872277 12601833927233472098 2912671352952594390 4965640322094265473 16218316898502716634 8487015194545263342 15013855005903013718 478903662508051684 16830771168557550346 16291435370671129071 8121793773888387003 17383902215829714470 2023624656491197365 13689297000594880234 1555011691198895856 4874089131679816047 16530120679481487792 1000233101299487194 2336446467201938583 15932253645081048072 16190752957383669077 17148442996136236817 10798820251130433237 8409048046149991598 5646534248187215693 14950442692713136113 2237681731707091336 7765678034586018905 12220404688631887242 14268931431042777761 3348766984313837536 3816510440947250675 3896832024337736957 7404208587375084044 2457890507964482532 11886206494107235598 11885726907009558030 4114058056194117549 13289496268973097811 6221155367975139374 13176888905563826828 12608627528177093563 14352010454831381488 2762512264288436616 6628704138800107511 15015241798054935537 7854946982615391619 14111118565172709656 17113933618121459863 2555557621329240172 5940926487201958726 2021088327913085923 710025453592084135 13278310978594944938 2904199872110385782 1383069597870290250 6027019272334665953 18130699182542340724 2506697907936818062 14674703387115311938 7632265623242919200 16391752097986804635 14151961053405002496 1253746510218228790 16793109160937353108 6684352884951115936 9644410764609608297 2905040272659508891 3258317861615195599 13126891831937224126 13252378240564259909 5598894614820246672 15252742563953747159 6385284627466578101 2817936429661532094 5393249168646389864 8891583404796022504 5992720627165897678 54269116854485909 7821081406254891426 5505703722153316003 3562345994805026624 11226279489319408042 14324692868447314872 3214563896666162741 17836725451037120356 12903766557953782027 6573246213922292413 6070251626572309342 5982733192474514224 17582035529826430271 4116361770611759507 514383301792950529 6423993289944443628 7745443806618366961 16473953583176051553 10072129000685184294 16381228500829580591 11383131354542989184 12636920639271282683 14347774743097163795 7440360963217900560 12411281872585064637 17513951036613645144 16744464064849412862 2051889730964810253 6348691070868805662 5373423407547297208 10711283765786500699 6377970426102193194 2502870875588311852 14084300189599224174 1787521717787323725 6198772916031951585 7094964539922466116 15683253245403570813 15914655665280709977 4233108458163241398 15438841485940184541 3815271506562323557 1475606370628441645 1011216211587598148 43939081096840852 3705616522701716559 3131483696652007365 6218050131940394961 15027115920031643554 14598715996631215035 5459498295664529180 12783703187012533876 911757545350302325 7126986864661498818 17060590106374923929 11060423153135965687 8949717020840737986 3945919828503396603 8465136676309814657 11217961379624667420 1104844654080939649 5266996480581040452 10871479168861896175 16714248046160299624 7950368556262065580 1566243766697246972 10953289284856354202 17961509269893655002 6129820851606491088 4130595649719532925 7823624854113196103 13507910750965738663 17776114268546083968 144
next_genome_id: 10000
next_species_id: 37
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[0, 5, 7], [0, 6, 9], [1, 6, 10], [3, 5, 8]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12415538982824192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9037573745524679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4267794112795547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7568665605068196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4312518989026548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9798689822413092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.549689276675004, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2402200651256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35147459756307037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6006972058142157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.535424084589809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9335404750642082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3622387104884972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3190823653672982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.502001413720313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9831625812726135, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.216155967729767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9919382803661769, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6547396006873469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.9919382803661769, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.724574248523153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5393487942819637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9318786500818561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.411308215586883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.011782911966654597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1778485805010542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6935314008622053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.055912111051717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1774313222879833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44821296622731355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.782461971377549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7884918353590111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21953787177831763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.10137499527161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1774313222879833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08931837924262043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.996034234868934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10689985944423275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38714204587441314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6558411959491728, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6676457643559517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2402200651256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9523430124184544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0288939625999263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.535424084589809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8813234002285009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17590045220945943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.024843837998116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.007029450244699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.430867471548447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26953839739141305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7325092658302118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.51813481795365, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.141673902220642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8820093923619616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3082115847182364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.946693540211601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.018202065448972307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.865116631961418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9451199452060308, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08895156530862211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4267794112795547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.411308215586883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4444472391290746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6935314008622053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.055017570114763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9876932442488389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.231826757423789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340004630451187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9714080316860934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33494273245057515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2496215928511076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.400217820819675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9611351291544985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.628665809691957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7790680436057837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6196121738101905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8771281816057375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4005432979104815, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3022952436736098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2056395666346353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7152498922949075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.348845085008666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7308039222528735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5472541958843831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.408609132640762, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47891587410143815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0296469703699427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.976189037239726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289661219045198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8555973104066283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3098344875576302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4950922013963669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289661219045198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.490557633747549, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.436744131071348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.400217820819675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9611351291544985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.782461971377549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6285904132464939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6196121738101905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8771281816057375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1644864693938985, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3100682656333304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.46077092114098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9523430124184544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.242966877747303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33494273245057515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7919506194025674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.939129481021572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.135616983663429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9634161250166633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1710538092945595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7913237723204611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.135300464062976, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17590045220945943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6623709643677502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2182362024690214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8645645527270885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.436744131071348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.400217820819675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22308705006075855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6196121738101905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7561904746939585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18942016998912975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6623709643677502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9914516044126167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.1636293637334285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0074761000026933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9919382803661769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6980308431937866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3304780726523581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8105296163943456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.985304712822622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0219249358935305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1442029278908814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4832517328058671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.339595111555463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6529160444152913, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.024398123663214588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6717621375805742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4500209560830943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2730846105232476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8966382740295775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2402200651256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4281449071706351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7781837017810462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.441500827127815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9335404750642082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34232653930810963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0955655717998316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1644864693938985, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15617371297371951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1317339880677584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48280439061373004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2444986783787029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6778525616665123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4615559205677915, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8943957944559453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6752061828713818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.430867471548447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2843892795205334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7325092658302118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.948371736706179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1774313222879833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.661112952214244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.946693540211601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.430867471548447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2843892795205334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6529160444152913, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4281449071706351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8869508254205962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9935328105593483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2843892795205334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6935314008622053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05415422503432517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8982568684083105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.202125941646615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9027427461109412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.135300464062976, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4001937305720085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44392768700800445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4621281965756381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6778525616665123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.998593104511305, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.683106841145204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3044366386717672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.6033452409571485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.996034234868934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1710538092945595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38714204587441314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.111730648662867, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5209649003194059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5688690516921161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6137310559082421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6778525616665123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.549689276675004, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6895567928461918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1442806458624797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9421418483387793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.430867471548447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38943738830828256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7325092658302118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7508487037478715, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24980842683220292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9453175774365916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6444108625951916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.381277081074047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1464978950793876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12415538982824192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289661219045198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7436531687432195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991086837767045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5681627678618866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1350351315520053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6286196386762389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7943931978440908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7573034244169766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6767019610323444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07736296617890481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.400217820819675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.939129481021572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.535424084589809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9634161250166633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4463533525088588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1644864693938985, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46713277552128396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022905695826600306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.946693540211601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21620286594913402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38384131501544994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6444108625951916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.972106454380019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9798689822413092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4818138991321361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.363375957903198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9874017030919544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0964018884376627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6938584537262282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.299731861673362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4907407966149947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3229541329643278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.946693540211601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2400413224826234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12415538982824192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.157070298589926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.586421950122078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42385572990097947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.068335411709017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2678764384675807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4281449071706351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9938253871391298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5821160356188081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7325092658302118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6529160444152913, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0335404037204006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1774313222879833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08931837924262043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.946693540211601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8955325881955383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12415538982824192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9825471526920821, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4267794112795547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4621281965756381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3611899751455483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1475548207323913, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.241842283146447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4810568350891407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1957749302896796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.748266043517781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8474119341718549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6935314008622053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.246513483778351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.962704220034489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2532334503211724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4035739071556762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38714204587441314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4615559205677915, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17590045220945943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5459374451676924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4866256861316292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2111407008099235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4365836456388212, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04951021642990727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.746983412957559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4900687058310718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11253010058286284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7832482588439305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18527644462513626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7201395077112653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2651285475847054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.097378648964849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9579823688344555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49727099837123667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6482305143466783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.7610288140112385, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6915905475445729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.20082272137754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37961724785249173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4108954177615542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.644930007328088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.18592507605081, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806034570033936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49727099837123667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2651285475847054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0749987718786054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8231448737221719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.01120558491815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.681575868663771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04398145485388208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1410778227198208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9042466711699959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.705121371789626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7359284851046182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1538404072007402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005056935042833777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.5795818188813655, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06255377221381264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.047217375422445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3265534571311894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1653179052160088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1008709562642438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.845428235530286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.403842401423844, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.047217375422445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.298937002379956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.463058888010951, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8543812217956974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27951587932700805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2847033676362456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.805512978194785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.568712052669968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49207454243958965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.094726007758307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3459030621764803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49727099837123667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8809441492968912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1165847939541742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.251984016342417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00740816014882395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.024859023170307082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.025027774098162814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.20082272137754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42172869536539825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26417705564696164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5121051550547461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2847033676362456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6745613113755615, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8543812217956974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5657109109864833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.20082272137754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1356871205579223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11690186605401642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.271305042354133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2847033676362456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.691523998464668, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.804539628997377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8930962401337714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1410778227198208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.918472860448809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7359284851046182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0552637652079127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7010902725763406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07668308920352979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0646788130246176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6216047558559015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.226159733582019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6410489364154284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754476772516913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0029995034557654954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6201584059063727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0847074390498674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0785532907531752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2847033676362456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.548880540565572, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.17773608165221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4094642488877214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.032261241671203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806034570033936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19921275395591415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8146361450058452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4648070297249376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0130257020410072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754476772516913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3829360912068644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3894551100788911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.009600189548135935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5674009998853566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3479553063242309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8723896379503198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.712806080920384, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5445515120457252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8988192067770311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3268754195891426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806034570033936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2651285475847054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7609728196367254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8201899946717524, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2357260597313825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4900687058310718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754476772516913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46596133577684895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.176773932034158, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.247621454029684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7359284851046182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1659296587402959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5213010427912568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.5795818188813655, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1347293355915755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.106492270110332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4853593174758424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.327423479060889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.350343728937447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.787693062848177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1168591457991217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806034570033936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.136995045681945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2651285475847054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.5795818188813655, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4900687058310718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8443024875038655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30894561482267996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.021353849439118, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.769433456300533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2644184002311003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809558742696427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4900687058310718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2947246385540579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06255377221381264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.060858728517633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4900687058310718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754476772516913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8543812217956974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3158703733421966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4108954177615542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2847033676362456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2942605466193826, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4009360248550866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49727099837123667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2347822451473054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.181010783453085, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.417816524728296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806034570033936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6817028297649816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3546161203595433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.814623692046684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31351429416726173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.722221261897666, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.680872380535428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2906640899019277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1037893608179745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5433316413072652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2651285475847054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.325497097505237, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.045129043309822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5550735709126315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.001432745541772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754476772516913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2651285475847054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8536830751736229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49727099837123667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38283451626754833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.591036855075995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2763407611956026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9955420156831899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04951021642990727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754476772516913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161945672421662, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9965, 9969, 9976, 9987]
    representative:
      id: 9823
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6444108625951916, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7289661219045198, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 34
    best_fitness: 10
    last_improved: 97
    created: 91
    members: [9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9966, 9967, 9968, 9970, 9971, 9972, 9973, 9974, 9975, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9865
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.415617073320046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1410778227198208, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1989425150671884, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.27793546994294804, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 36
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9907, 9939]
    representative:
      id: 9907
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5155414545628783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009808637943521437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1016384220679124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8788373738018214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.851510591790235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6179105740644095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27599831724619783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7478075604846486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26386186132362854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7453592538727261, enabled: true}
history:
  - [0, 0.6334351852122491, 0.006334351852122491, 0.06302600515074928, 0, 66, 1, 6, 10, 0]
  - [1, 5.359560024351362, 0.1882285612578672, 0.7513513335093398, 0, 183, 1, 6, 10, 0]
  - [2, 10, 0.6706969589873911, 1.6609529014722824, 0, 295, 1, 6, 10, 0]
  - [3, 10, 1.3225148312041437, 2.2598700125795896, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.4139352663056632, 1.9841763936872199, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.6423644772905004, 2.236300993999647, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.4539589147333727, 2.1726156562572005, 0, 600, 2, 6, 10, 0]
  - [7, 10, 2.1525132978245427, 2.673932486825255, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 10, 1.4517662186764284, 2.405616148249253, 0, 800, 1, 6, 10.09, 0.07]
  - [9, 10, 1.7330806109527808, 2.4560343712781436, 0, 900, 2, 6, 10.11, 0.09]
  - [10, 10, 2.1878139209311223, 2.696883757285832, 0, 1000, 1, 6, 10.08, 0.08]
  - [11, 10, 1.7890364180312142, 2.3580072841885538, 0, 1100, 1, 6, 10.08, 0.08]
  - [12, 10, 1.9510197375366443, 2.6864239979841593, 0, 1200, 1, 6, 10.08, 0.09]
  - [13, 10, 2.424389794180118, 3.116455424822598, 0, 1300, 1, 6, 9.84, 0]
  - [14, 10, 2.5209034882071184, 2.8966818575637836, 0, 1400, 1, 6, 9.84, 0]
  - [15, 10, 2.31842680260887, 2.896319780930359, 0, 1500, 1, 6, 9.75, 0]
  - [16, 10, 2.2106299566991936, 2.8404258194313763, 0, 1600, 1, 6, 9.78, 0]
  - [17, 10, 2.768658807392401, 3.3280915423557995, 0, 1700, 1, 6, 9.69, 0]
  - [18, 10, 2.100939208926748, 2.922945568475388, 0, 1800, 1, 6, 9.78, 0]
  - [19, 10, 2.472397304892678, 3.081161282349664, 0, 1900, 1, 6, 9.83, 0]
  - [20, 10, 2.7182553251017545, 3.214580671798142, 0, 2000, 1, 6, 9.77, 0]
  - [21, 10, 1.7058945809132289, 2.3043213988475677, 0, 2100, 1, 6, 9.82, 0]
  - [22, 10, 2.1682760212161862, 2.6362909058367534, 0, 2200, 1, 6, 9.8, 0]
  - [23, 10, 2.500467054940346, 2.9260811293203597, 0, 2300, 1, 6, 9.72, 0]
  - [24, 10, 2.993042341537205, 3.2875577955001316, 0, 2400, 2, 6, 9.69, 0]
  - [25, 10, 1.8898690665460212, 2.6066226462916102, 0, 2500, 1, 6, 9.83, 0]
  - [26, 10, 1.9755899821625675, 2.699851639776721, 0, 2600, 1, 6, 9.93, 0]
  - [27, 10, 2.293467178703827, 2.662009382370376, 0, 2700, 1, 6, 9.93, 0]
  - [28, 10, 2.2455962751585066, 2.5621480090784554, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.4488930397498874, 2.8735563044871406, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 2.3560564725701805, 2.8522521678882513, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 2.8035592634805897, 3.1519563497106686, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.4151733320295854, 2.5310815996555194, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.1774475216518794, 2.594184953342178, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.5846249944017843, 2.682214650195261, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 2.294811326739668, 2.8461700150286138, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.649241287417354, 3.1489401135383583, 0, 3600, 3, 6, 10, 0]
  - [37, 10, 2.3134351885244615, 3.0146659693498785, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.268874932459534, 2.9404430542024427, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 2.763824963592585, 3.1368793705925406, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 2.5904637651979443, 3.0075276860648246, 0, 4000, 3, 6, 10, 0]
  - [41, 10, 2.559060293460468, 3.343964928416085, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 2.832865387237131, 3.250903325947712, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 3.498697116836486, 3.5725189479186104, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 3.3700611223256773, 3.4954768723421314, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 3.2320200019571352, 3.367427088112292, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 3.9109889663360695, 3.7785379568204243, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 3.5503844743259303, 3.458436130014772, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 3.1411831377513164, 3.281463428886512, 0, 4800, 3, 6, 10, 0]
  - [49, 10, 2.871686079543553, 2.7529441865077287, 0, 4900, 4, 6, 10, 0]
  - [50, 10, 2.5206741127839662, 2.8389886387598264, 0, 5000, 6, 6, 10, 0]
  - [51, 10, 2.70615428516834, 3.0362941141253996, 0, 5100, 3, 6, 10, 0]
  - [52, 10, 2.240973806548707, 2.5994236383592537, 0, 5200, 4, 6, 10, 0]
  - [53, 10, 2.1230519847022973, 2.543419272238325, 0, 5300, 6, 6, 10, 0]
  - [54, 10, 2.543942300019745, 2.926760547435309, 0, 5400, 5, 6, 10, 0]
  - [55, 10, 3.0849882629275722, 3.3510508774465504, 0, 5500, 5, 6, 10, 0]
  - [56, 10, 2.882051305653527, 3.3583436558782642, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.8112159797147207, 2.653417854957226, 0, 5700, 4, 6, 10, 0]
  - [58, 10, 3.321282120912972, 3.20270978194087, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 3.040338786846017, 3.4422788291033224, 0, 5900, 3, 6, 10.01, 0.01]
  - [60, 10, 2.6915176806266943, 3.2172983942611597, 0, 6000, 2, 6, 9.94, 0.03]
  - [61, 10, 3.1714205911326214, 3.1915660388576654, 0, 6100, 3, 6, 9.89, 0]
  - [62, 10, 2.741078411688773, 3.0191649618209944, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 3.07960345751949, 3.172035744368534, 0, 6300, 3, 6, 10.01, 0.01]
  - [64, 10, 3.37348882426463, 3.6760714241297117, 0, 6400, 4, 6, 10.01, 0.01]
  - [65, 10, 4.020231189278518, 3.6748015327728956, 0, 6500, 4, 6, 10, 0]
  - [66, 10, 4.372401752210654, 3.9043210542733764, 0, 6600, 4, 6, 10, 0]
  - [67, 10, 4.792076954583411, 4.174798612689748, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 3.5109348401529195, 3.448858234012021, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 3.5503152660446036, 3.5695455024347935, 0, 6900, 4, 6, 10, 0]
  - [70, 10, 3.927697995780777, 3.688763840088696, 0, 7000, 3, 6, 10, 0]
  - [71, 10, 3.7181771277570412, 3.8524362907558762, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 3.313098534330949, 3.7327419266209474, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 4.327103377607792, 4.050475970480878, 0, 7300, 4, 6, 10, 0]
  - [74, 10, 3.667265853325469, 3.7883692785407455, 0, 7400, 5, 6, 10, 0]
  - [75, 10, 3.374211681147117, 3.5901156952459528, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 3.368423440302604, 3.832064371906193, 0, 7600, 4, 6, 10, 0]
  - [77, 10, 3.7745212138604813, 3.8363793459345876, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 4.268407092803471, 3.895383076520285, 0, 7800, 3, 6, 10, 0]
  - [79, 10, 3.8115903865371727, 3.834616948851549, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 3.9718200570735536, 4.049857813864181, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 4.35615281756613, 3.846283226080762, 0, 8100, 4, 6, 10, 0]
  - [82, 10, 3.9955840773882687, 3.9563449662017587, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 4.089145864150076, 3.8773973075582604, 0, 8300, 4, 6, 10.01, 0.01]
  - [84, 10, 3.9804011389979728, 3.6550538354906075, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 4.235274659700477, 3.7328710830306204, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 3.7183705820115223, 3.588241030835953, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 3.4862973024808057, 3.5482129936944156, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 3.8790672591501827, 3.8891824168129383, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 3.482426437602772, 3.6782151310723528, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 3.57353019807685, 3.4712737594641507, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 3.459435264021568, 3.5756146458087468, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 3.195495150828255, 3.249884093728616, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 3.1112905175234236, 3.4128235647940595, 0, 9300, 2, 6, 10.01, 0.01]
  - [94, 10, 3.6547353823627735, 3.4288222538042654, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 2.438115715583688, 2.859970104051883, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 3.078068154753274, 3.461693209584291, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 3.427828064399656, 3.2971976813458705, 0, 9700, 3, 6, 10, 0]
  - [98, 10, 3.290470353222823, 3.3153637851979165, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 31bd8680364d37ee
