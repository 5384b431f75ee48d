taugait_checkpoint: 1
generation: 100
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

rng: 5054383163282045732 8924013137722430190 15220336339763947547 15952144987414032561 622636053871224934 5552892312004725605 10270621025292021704 7670828867933372960 11266688856178247191 6458580165135176736 8629091458995022599 7941733825297686948 6385578038848509375 17700377470506256095 7809648773883444167 10949113428674096157 11312352893611416404 242057614435808003 14491316974561117632 5316236604171670449 9056001832759138856 16179041047492066930 9897800580268255394 7108654019108009092 17953953031346980334 1493453203054319037 7440391618972024835 15085879400912863080 3396835175605605125 13273904010746619659 16274431328989495098 7394414318209019949 8542908118172976593 4180342425145894080 11747248714761413212 13408053075080952892 780467694156948755 7981427921097057989 797409379902955678 3544182642742709564 9980745540579643583 10223542251204130214 17924680783857948187 1305859451596474994 17020950632293285489 1846568361713627010 11365105843135959236 9100576554569250744 12286149645002855402 9564615579419371430 5542574744943544635 17526882025651012959 5721898960903691095 16998009633027564801 8935325882749654992 4059385597031406356 11763789345747750886 11217824168142846805 8430227468213322326 1811427405007085393 4344737630137831143 1319217876042536408 12072081255274141988 2076584127131021436 6446724861309796796 16795012853703264371 16151494537137580529 5271107360952961283 13355526990502467730 14822485757493501065 6502815765442604140 12505708734203201754 203178612645369057 16689484346731929577 6615152494059893311 16992373092919140823 10752492467387509585 3613308179571938339 8978697601911094595 715660063181543269 5105779838494545273 2608115989730345692 6198147576082109525 3680260516701917673 10475166068156169242 8029122410466058726 3415772420256449852 16103706301959843288 6235445181385097372 1614698055916232627 1932091522500915778 12829494198612884851 12621879623282291781 16443252240316663438 14455418870213018494 12726723052956127368 17294150790491218559 8097475850292232945 634744826851706634 6380137372861656030 10350664963128541456 575741647920184695 2439693665521051221 8933359941278227254 6078551609740892408 5617196850549236538 1882895540079409717 11320321551940754440 7649366895784589254 18354368307221959481 13953424249258023123 2529386582707412467 3687567077013871038 1742273420232942918 16538600855484596905 5967613815096559206 2043691830504144606 4868482849016325458 14549371984017716828 2148407672725440646 3359356722015935540 18276922681419865432 11597585680768194097 16660345776052382983 4952975953474182055 8683956973365919397 16596019669001247402 16781419671593035117 14350519935731624841 7106406467931586919 577026586258119119 13878477025500561263 17056447921908015161 4282838992858308172 16340819007212277176 15310551713969564708 4125461978512522776 5412226761799693956 13974086485240503500 16104553561121162707 1301658400515185606 14603110280653547008 4265437344606795282 15143503663588367458 10194901036981933483 9779880487133062551 2593669436946107262 11480254270723414576 12105233873678247961 7147249109279714399 11458246007099775676 7488768259554365574 5862540050741757790 9493840974791314954 5349219987272123621 733000593716748316 4869322337980456370 4267183006773519107 7463626107702297137 7913794982234372378 9531110764430358830 6307981633123420268 5158365518406405986 13412939701751474949 7054963630600986759 14119948002383341900 2103237543940259273 705533866005589373 15851471279585692310 1830689378910645812 4760378058671452848 4354456478659202328 390583771831513429 2252272778514866511 2958599365242880537 14933572896164541615 3279561878793189424 13960611935608117107 17491861530993659828 15034148555345074411 11088667547970872469 3482510052776566632 2135756435479716753 6210994495124937545 17702197814247346207 14994371719539174018 10273482731911498713 3302665196433786363 12958589316061361183 3929143057801899947 3089149701415586528 2467923048721107441 4413391331087718269 14988245701697042416 17883636142652859532 6241646529799096875 14923623416256132084 18197196604692090197 12794197073193877751 229315265968764003 13369872706132980990 10341531711724093324 1452168092254477555 10060051736486526753 9244192573724326360 4332220665155268929 16826529919260268936 15982214604787402553 997040886340753084 12927631572955230781 14082043666350925744 14532958958296854488 1072159994815671668 7266750922920812817 14256137163251173111 1640233533579430107 12715316785834277375 7633233689409862761 16129926543460981696 14906921439191825 14668856701917042643 9652186770538117940 2748209667861580055 16215329985340829565 7382209044612560477 8614073428864382294 1473439896145259585 10839627494460469300 3449854551103222030 1193631590955204526 3963074696116502395 9458081266341840174 708174125147490400 3092138546620697455 12117065658870824787 3700477341255431488 3952983820475220007 3289268378474589264 4198793228458945465 13785672054531210230 14958096503604134389 14741856830507951570 7627389641039515423 422747890036017419 16481486389883241933 18021821698989323989 17092017672456946874 622463209445912413 209662205576679513 5163040868434827706 14554585155113550180 395069849966908575 17379241871076845017 11320844825844284273 4709574695221060032 6945263455116670252 10582274634036513153 2350420929087967832 3819200629216304197 3932785440200995560 255650349525912205 17636377472047411301 14237926275182921309 10891144077886858578 2483374229404772897 3274856532722467591 13300480149054155974 10006022326041113037 17724922459576280175 13999473661193009205 6403081790875627218 7295514190055425806 3729243283962505558 6689194588312375309 16486480160189585335 6652573059166993295 3998983539601829376 6139803788485663863 14775182555145479429 2962240224108043611 3217660123894737070 16686668602890725105 7889814598020554841 13845719624756634078 3006515253448467513 16625424496646771930 8267809088493079491 12836590479651592572 5104763209681112763 14432837634071976845 5569459985794251642 3594863865159686053 8695869713366060858 15848988084941682874 4327795220149244867 11623269090740246018 2351044112460128906 6977368164887150980 7092841501012562310 3593102759069577439 17349977062204741714 2709616197673609480 6957206275870382707 3810240920950502190 12215794276474435331 947126916954655248 5769690331916255772 6661910456729824202 15969099240274170994 15727564382131781818 536908355416872625 400094047595740558 132
next_genome_id: 10100
next_species_id: 32
threshold: 6
innovations:
  next_node: 10
  next_innovation: 16
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 9, 14], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 5, 13], [9, 5, 15]]
  splits: [[1, 5, 9], [1, 6, 7], [3, 5, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2107379186696114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6678306492686308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3244623239002435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.303039587948507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.252670003269844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.899486657246205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07743933071134057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5902865878317618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.258318538778598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31520336777512115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.771158883345594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4382370411408654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18337399054660408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7696210715376831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5792510079296274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.408983823537572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5301264537424151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5835111082350983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.381270934115913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6633323941403662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17613344271590398, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.498044138856885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.054461472142683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4875147803602079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.612671618060903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.464966152836754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9543062612315565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.258318538778598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258866743678204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5492778462783159, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8170978025877658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3361441054950576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.252670003269844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15863490108499867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4315289388736726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0718372187821792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5868907555550118, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1850687230970678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6352229529638932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.558582366577599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7015111078944479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13832464905739728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8881673338341155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.696815950366782, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5939008296096113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0880725105595355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3332586835394546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6338553509467275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6590084149503377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4831742274749216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.776671886884955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5117691129057214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8863729049731979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5425428929739672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5958573325348118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.257519656515089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.572507038648939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45848318502399626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1840247746375137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.058228142457855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404991300691763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2632237099193802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8397267366708463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3926713319226867, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38039430890071113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.525981949022483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8594849484219969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.438764386397856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7740103056173223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1975591161939036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.906643347044894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1916342619466525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09354132683965333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6945188941605902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4251638480281445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3244623239002435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7565599204560183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.46033019679838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7972257583891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.747216590698635, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29342167636002914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.372201646768699, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.436169514109632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0027049470905591774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.8174477121372625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31520336777512115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.771158883345594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6438388793144205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.778547145725547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35965788778698693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3754870912619863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5792510079296274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.1980549003549275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.501265710070681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17613344271590398, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.499929312507104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1422549990733524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43761552405272863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3520299888283884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404991300691763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.024679458629643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6345052060234789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8255149705795586, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20342350054350522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3501138915264805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.362167562630445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8861637558510806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6507365612738499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.333127297856398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.663841428372689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3969526515116837, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2480368519190564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.144531299645562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.436169514109632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0027049470905591774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2943615259521287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.362167562630445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.105504540711928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.501265710070681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.633537572616577, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8170978025877658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.694580988708263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6678306492686308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4838653922130424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.619272586131704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0718372187821792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.2707371081098655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.303039587948507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.446831398370205, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09874297170198768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.407021841915273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.899486657246205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30579615749731626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.398467966213115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.081487686124607, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7655567111133639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1805747076869939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0422604030675497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17524543190816955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9644062197106916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.062181484985295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258866743678204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17187426042765738, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1241024253787801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2114968577645484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6633323941403662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7038754813510868, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8170978025877658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6843712151089187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5486174977246492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14946509359850585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.46100254860075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1238588117126787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0718372187821792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.258318538778598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6795375509436559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5492778462783159, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14694271483722332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.991148604377755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3244623239002435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.129823530076494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.364009706189877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8797895690991654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2331946811110306, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02553814285287198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517941799928633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6257062640397515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5109837563072397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.814804779468622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.515835942651775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44880845048089424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.991148604377755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10911619477818735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.899486657246205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045179525358099326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8143092382678507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.258318538778598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40207727202946064, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.765468969438909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.974892929465008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.129823530076494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6633323941403662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8166222402594996, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.498044138856885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5542650542640626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4875147803602079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.612671618060903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6242225975739024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9567252711494625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5000461755961532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258866743678204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6762384188270582, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9952884521419627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7228794303534167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2100379701262796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3616140801023748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.922883425816283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12274274755119632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517941799928633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6257062640397515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.026933548751207792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.549206299685105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1525900093801433, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11620663676628026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.508710136280091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.378336441905055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7985606652621656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4485109650034826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.633537572616577, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42690786384340235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.361200011007656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6352229529638932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.185246505492863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2452867637462695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5917348601309023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14694271483722332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.991148604377755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0605900224262461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3244623239002435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19084187945241948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2899837497034583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1702654224411126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20477887187603627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2331946811110306, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4021016528043013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8863729049731979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.436169514109632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0027049470905591774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.483208538975957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0517006563226214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10454001659905211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.361200011007656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6352229529638932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0297829354735235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20509151395488612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.775107066889945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8656854964794658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5301264537424151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.995919962583633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6438388793144205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.381270934115913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07782428572327493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.408983823537572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.610421471530316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6352229529638932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.558582366577599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20509151395488612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.775107066889945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17955442182531545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5590650694548941, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2943615259521287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.376727589151428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5953585846180145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3244623239002435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297643145609061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.906643347044894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.501265710070681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.498044138856885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4875147803602079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.362167562630445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4798812209598227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9567252711494625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258866743678204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.633537572616577, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31520336777512115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.771158883345594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5425428929739672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07782428572327493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5792510079296274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.408983823537572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.953933157683466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3598133712507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5486174977246492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.058228142457855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.127623611656466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48700726161327257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2632237099193802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.258318538778598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1769504503125585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7277322946024748, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8170978025877658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8967635401603453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3430499723876874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38707221462876523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1710609194321968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0718372187821792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6795375509436559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.514958017054984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7655567111133639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9058535075688966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9112148573389423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0422604030675497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6467637366601129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48807687107279163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.9769167328692445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39680470613296925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15363467871826808, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02553814285287198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6678306492686308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517941799928633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3290353495344324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41945402287337075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.859938175444452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.303039587948507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5301264537424151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.010172411034566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6438388793144205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.362167562630445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.130888451351143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.027198029148452367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.906643347044894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0746464861442597, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3915530398886315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13501823404507107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9112148573389423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0422604030675497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.276999065112755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9644062197106916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.775107066889945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8881673338341155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3145053999879774, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0376776315772351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7655567111133639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5805813967792237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7985606652621656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4485109650034826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.747216590698635, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1241024253787801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.991148604377755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.246171838333752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.129823530076494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368415000915661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7985606652621656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0746464861442597, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8117325240885218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.771158883345594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.778547145725547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07782428572327493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5792510079296274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.397937592371683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2362444102203622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14694271483722332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4281846648857948, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0605900224262461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.601992091918392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9337095450192671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9157820569885085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8797895690991654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2331946811110306, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.438867220582983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6438388793144205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011774846188131596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9510584759005722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.572507038648939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.559446575754365, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8170978025877658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8234488045173314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5425428929739672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06698767763135034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.257519656515089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6795375509436559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1241024253787801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.991148604377755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.362167562630445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.129823530076494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6633323941403662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4908095461940868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795375840645725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0746464861442597, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6791182315376176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.991148604377755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0880725105595355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3244623239002435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9388388501357241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.024679458629643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8797895690991654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2331946811110306, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31520336777512115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4563562410094812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6122056009476207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.778547145725547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1785458627836751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07782428572327493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.237654425023084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.408983823537572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3755448082623685, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.498044138856885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.839924483374979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4875147803602079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.612671618060903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3653140030707664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9567252711494625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8791129598142611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258866743678204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.374769916549429, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2943615259521287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4327390594301836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14946509359850585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062362041564659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0718372187821792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.308852360875926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.501265710070681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5868907555550118, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0376776315772351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.937455732786925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445269090684892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.362167562630445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10901142873020808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021234874700016282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7985606652621656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.989002003619653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3283197292984026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2788336143984589, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.236754595248647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6559041304874125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0160159427591746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.027198029148452367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7617754464320352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.698236608177716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7160561715557037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17613344271590398, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6791182315376176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0117881736099656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03160681069248383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.889407538727092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9388388501357241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5902865878317618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.954298293643972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 7.5522414168599346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5117691129057214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5590650694548941, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8141784755674495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5902771052844324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5293090115053236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203113248555426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.817531770909106, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0249152853697057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4050966420235398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1377805785825417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7120182940245856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8174205244421273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6159045997647141, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4044064795427187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.238220665831204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2715462881816577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2304975170636947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7585849483273688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1099076928517229, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1579362405743305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7432026811873005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11765963415893904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1308945409964735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5410842422994209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3694085134555332, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.496471407779449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9517866441794018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5003000919194153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45995129494423065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9187151733616903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.562826803524078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.381048595989058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014106200745111819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7215782729073316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.154235133046323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19537297676596532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2780675599060318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9312520941374286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9851671251993683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.933385497849863, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2596424937606767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.675214931954665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5613901562881796, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4176376798996906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.241842758026944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47705831412691335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3170543495423068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3584804325075428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6139314627970966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9695815133239027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8478027342467644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2690221508509363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2612911998913472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9638950406420459, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.716889033179273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4711362244318567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4480968053597637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.44997178054984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9539183516116666, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2489703051389904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9531759470459087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9895420574390751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34402278251024165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6653896985187524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.513172303764102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7185900957843518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420505392646085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8266622868276279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8080649469218439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.635548203579378, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7033827062959321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.950188459615075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0625786387614884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3143964822297851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.302963380016038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6107244981776363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8148357991264104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9011767797860238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.553780087598313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5355652441488875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8141270424769635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9037914696615417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2171915778566824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03455283066926623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1199484889302633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.196619760548979, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13224825773734616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763317511892228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3177782983591172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.682373333796409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1560217506368475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0027911279217037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571894298356847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5377152093994362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4212870322600508, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.077170303695363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.4400516311663445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44673153577552405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19983132219986494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6435091499307605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4754805112409721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15823331241847627, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5203353896470126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8032645389608203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.651415863411651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10170018860079133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9020180562441853, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7102136488833355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6405799378984631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9570424767289705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.430073295223813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5551667639769935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24746585984349956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614933565167523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517650362301459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3118015631780457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9956872247455231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.02364782913205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10042, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9942
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3287484140279598, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9635294329184283, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.367602380934373, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2918670440554124, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8544186009005523, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1658243739235963, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8854106527555657, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 7.654360035155209, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.959922734250954, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6176150085060774, enabled: true}
  - id: 29
    best_fitness: 8.32894891315426
    last_improved: 99
    created: 95
    members: [10077]
    representative:
      id: 9938
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.09354132683965333, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6945188941605902, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1233171193357463, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.30529482150055753, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.41752990647329025, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.017381189586834322, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1899382290903615, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8427591830500343, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.11539767807863133, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7803677783471672, enabled: true}
  - id: 31
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10041, 10043, 10055, 10056]
    representative:
      id: 10041
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.953933157683466, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3598133712507, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5486174977246492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.058228142457855, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.127623611656466, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.48700726161327257, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2632237099193802, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 7.258318538778598, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1769504503125585, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7277322946024748, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 270
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05185903155576965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1984728790716013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47867079891825615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11146429138599022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8158926752874283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6546373566970092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7490945635972295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09569883096438758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8044944701128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29811270093073294, enabled: true}
history:
  - [0, 4.818979867733136, 0.09049069830213707, 0.5328428018764809, 0, 97, 1, 6, 10, 0]
  - [1, 4.818979867733136, 0.09822124039292128, 0.5181136918443262, 0, 100, 1, 6, 10, 0]
  - [2, 10, 0.4463131167483554, 1.368210316779939, 0, 270, 1, 6, 10, 0]
  - [3, 10, 1.2570543334162807, 2.0958571943922366, 0, 300, 1, 6, 10, 0]
  - [4, 10, 2.2314509292034574, 2.5481582131171976, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.853982515376902, 2.3284416245796242, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.011442427717127, 2.376854415439607, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.2314279670051658, 2.498311334518662, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.5446428425995586, 2.6743113581881977, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.0938076782257706, 2.3517546779099936, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.354218570065776, 2.4944996294381094, 0, 1000, 2, 6, 10, 0]
  - [11, 10, 1.9085279985926973, 2.07777644175014, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.011527226414219, 2.5525071189613984, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 1.868372840694515, 2.2885858512378854, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 1.9449753916244648, 2.167837501707996, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 1.79441692726864, 2.361396544744852, 0, 1500, 3, 6, 10.01, 0.01]
  - [16, 10, 2.035218415390376, 2.460557893129159, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.3956873105365672, 2.376738188412961, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 1.9364982469564327, 2.453798384998766, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 2.396994345126652, 2.771433880150298, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.5471995833249625, 2.8625705342110286, 0, 2000, 3, 6, 10, 0]
  - [21, 10, 3.1026933432518873, 3.385712317859045, 0, 2100, 3, 6, 10, 0]
  - [22, 10, 1.835803718554113, 2.5915969006843, 0, 2200, 3, 6, 10.01, 0.01]
  - [23, 10, 2.518175112243718, 2.837902352760058, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.854827125264377, 3.212234853644649, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.810901462341613, 3.157490993748693, 0, 2500, 3, 6, 10, 0]
  - [26, 10, 2.770060091717701, 3.1202977731598986, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.260478703402761, 2.781917374792517, 0, 2700, 2, 6, 10, 0]
  - [28, 10, 2.7744177512992962, 3.030641317975221, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 2.59658950464147, 3.2915946841822046, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 2.4877807327864874, 2.6887505255459367, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 2.582791535391525, 2.6777514175477286, 0, 3100, 3, 6, 10, 0]
  - [32, 10, 3.136875366569616, 3.1921726228901006, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 3.112652259699043, 3.4853839885059883, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.794494823578024, 3.1083770145278558, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 3.233684203071913, 3.2767682699912193, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 3.1274571742250212, 3.471800221959416, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.488885289092262, 2.9436269063643583, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 3.2685475299065736, 3.5457440446168715, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.531216594561584, 3.078555245291775, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 3.076415414971915, 3.560343371998894, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 3.108259455320535, 3.4923062775538454, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 3.4772788356328332, 3.6705404859181066, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 3.2155644381661843, 3.7378248847833224, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 3.215070154094346, 3.653551380594497, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.4509730899104785, 3.341955743253681, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.343242110231531, 3.19526698566427, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 3.5705215552371494, 3.9913821389905775, 0, 4717, 2, 6, 10, 0]
  - [48, 10, 3.0362507105663146, 3.72897313836609, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 3.6866413473156943, 4.076420008237126, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 3.955084911327367, 4.298714594485067, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 4.7089721181923245, 4.56284071713625, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 4.293938348083028, 4.53363440268067, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 3.8197730806521877, 4.458994308722107, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 3.1116366370491755, 3.9050482389842447, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 3.5354219222368553, 4.126828484269728, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 3.4582217245866973, 4.228818378907088, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 4.217819505893166, 4.549935801950779, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 3.9131026309026726, 4.501652659308293, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 4.8836858249729085, 4.7128988871735835, 0, 5900, 1, 6, 10.01, 0.01]
  - [60, 10, 3.9449774353583917, 4.496481335556048, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 4.312198966717941, 4.515819817723968, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 5.175426064094151, 4.50846152344213, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 4.604680101618424, 4.531545323879795, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 3.817588933038767, 4.501774326030572, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 4.2210019617002725, 4.725345899789346, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 4.263624980999489, 4.336800077493098, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 3.234780100202192, 4.153362952743216, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 3.4927789849233495, 4.457830601267801, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 3.929238730510389, 4.610014607434305, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 4.305325867198, 4.28025423219289, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 3.511117175959938, 4.3312872110559635, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 4.358450426454711, 4.513844381966271, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 5.016346589672432, 4.464703751011344, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 4.222888352561139, 4.643371161784437, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 5.006102299496634, 4.542368715122091, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 4.89534800189368, 4.682539927077563, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 5.268401670166604, 4.715330425656499, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 6.190143865571746, 4.566714160923733, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 6.161128785024504, 4.460624951042004, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 4.610071312864388, 4.678948449101978, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 4.185246119378657, 4.642166202150182, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 5.716667509199948, 4.518937322493631, 0, 8200, 3, 6, 10, 0]
  - [83, 10, 6.023697975230536, 4.395764845276195, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 5.629899757733062, 4.4290523989273884, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 5.859154642502184, 4.282537728687015, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 6.290672321271839, 4.39649634176759, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 5.050096021973272, 4.814450169689909, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 5.904827551415507, 4.694953511150567, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 4.8152534712904815, 4.685621107817592, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 5.421634615406938, 4.6592484291477625, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 3.620310810861405, 4.4183816493115025, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 4.843460638372372, 4.6167893957655854, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 4.494753511343221, 4.743411408531262, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 4.144699205331707, 4.63324636526482, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 3.6317758267848164, 4.430614018167305, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 5.738917214336966, 4.72900456177529, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 5.091024473362759, 4.710391787599541, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 5.048606517878095, 4.833169758327978, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 5.100180989802522, 4.30839857832436, 0, 9900, 2, 6, 10, 0]
# checksum 9233286c3372ae8d
