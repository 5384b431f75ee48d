taugait_checkpoint: 1
generation: 96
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

rng: 17814887983727184994 16811122027459227918 13817336121074355774 9753034317145360944 4438453652863201251 14819455405875858542 14696972797751598329 10683800769548227249 10265181061033860660 12106028698618456422 1589238248345735334 624957191900166649 258623444353367035 5384394724406397213 705197086560892888 2507895751223807165 14321613667050459387 2601158426632515075 12023698599050905385 1607304228766781405 17035902133140537178 2255981003557836599 17024504824812787298 7797004054539652962 3238387829765761571 13175102223668822876 12746107535330836649 13666567046264536872 11265949167248030781 6540370230249922120 1876259786659843935 4623658482188489957 1770369236792951146 11659613672191381761 6519041911157651083 9376854811566151274 13705480028026306135 3434043739524095757 14205350673215824735 1465924757265815310 6841736197467547667 3775526131835271834 4724810611692752730 17024968881655847502 6959916326863472692 8876396181470494267 14242673605677110129 3573514513615006999 15214818462244768998 8802536166326491852 5381594271378683230 12458078552995866278 9294391377911704439 15899668601338795539 7193891211438866616 14915372511154356398 3127801553329794977 4599128172751977903 12858919154573150735 15702892627069283017 13455136447103132525 8249954464243702405 7476759761574686533 15579596678070503377 10433286219440215625 3675466854997269846 17013762372790482620 3065281214844809187 4135994554905228110 5465617101073815209 3840971079013941752 6853501076093532337 8952769252682524345 8383403649405760608 7599416016302129677 8174697232240547737 13794890255604145816 2949351491690239012 10032691808979318662 3476323650525155402 4783952881585184761 4314434275310065170 4315866380590199445 8462701080816701018 8332281237354671134 13918476916429177897 15715754418280398129 5310383666269020372 13382870786945439720 15309562658085481697 4214316384762190444 5725451518345606111 17935800791822670442 13987751430864426731 11189554051686414799 11074814691082961083 11994094061488260537 10153416403344684563 13487992880720362176 9178480538404515820 11748876218557569687 1178088923434122599 1393266699722799496 17711904958644811197 11471534938209805880 17037568152752943560 3025129569929199538 6028569383784063856 9600472299875623561 2455240614687279595 10309085752676082119 13071690190529101688 13988694893444530236 9673008399538644537 349033758210655795 8853236972462788370 9089800009372676468 4976620886864329336 3634683642930252183 7075233294788512168 4088502239497270269 5386875442823922801 7258314072936178510 4405294221279161196 11485030572279981791 12108093689465649039 10335817720373545450 16746701999038644152 16140362241141701347 3254987253262641786 5531017798399871771 8047060109891129382 16323590275988739096 12911665276963201602 2771098971062074938 14802881044000644266 14892876451756139014 10554761281814813686 14666360307258991111 15138226231232528032 1907183642290125675 12972478484834684588 9434892510167782660 13181208400747266168 11623494279603804822 5103164534452980019 8505793575532613110 11378073103395610892 14655851672591561833 5577384376810592114 2357908285987939263 13650375433004509584 5555823528751859519 13672047023504366703 5855510222379433628 2534073093209662865 1189023351530306901 5619692645177146166 4840543164462923091 5404168285927610094 2166808115755835032 11009007052826643025 15723835034866899194 9576320216067048751 9944976528276143199 3231634053313418684 971281253864256145 12910972154763983244 1668850981618198103 9561367366930422747 2330486436798865614 12679370641943269866 17061943163394403107 603686578943067538 66365585375794667 6740052597566206740 10954149634958809529 1759782963422974011 7706656652552471960 11422878540364224238 15753228287549653149 7302312543943209706 5951706049731985597 10934585277567276305 8409381387123381663 9022048251097156812 5344682279090844445 4097935648744121798 14874200852147759785 12222984724357448569 13009294020359710584 5144979582308172163 7272271894858388572 14246591150438445386 11249253500539731782 15018211058448523606 311147455208142460 3615846582053877250 2057890302872418747 5439213368809480636 13924558168791169399 18022230885854255523 12978202985785539426 11184164084235360265 3251858138551143924 7724288494884434918 11778795218844201550 804029866836611860 2779499205666533108 10729002621954430310 3694329296323441388 12909984867081118126 11427397642422503045 11755172286240291740 6941817235511598904 17323437176036622839 15743270786012227703 15377642903311829163 17583396025434051723 2216042762301677861 4790563505335816284 7128056885157732285 2481046984298233489 14349203246615382986 12920003508937188546 3295621412114891084 1776280365075616873 14289450736892098299 7214084752005952251 10062066247448822790 14687096424375572958 11871216679699507435 18122391217019451855 11138060143864287114 6170073494800191860 3495202599937206537 12351057230701276731 12478560085124868673 15872005085404025335 16404831837991093969 6886130973529740974 9060785224960909224 4624462924573313731 2538377974094144233 5677346735960968249 14011530403959073681 12521641802331067423 14300900521545659302 12611167963334064664 7116097003511918858 15982799000523034606 12513450918972558192 5537045467947206155 3129994218884846212 1767108447238456738 11522462168882950663 18017226279548094231 1719071761991483450 6549490966494162302 5872528768288745872 3356254346815060403 12029845811740456898 18292484853362232114 12025837829542623125 6961958841278404841 5771252873623119327 17815645122759165295 15693506132277787102 4788139701134040010 8216956110208696013 14787914544494995825 13424845988245111975 3218413643176375013 2306346368927962311 2129288346367233100 7046351502100414393 14727516584711572245 16851023057351840018 9085858317142279613 5105256614272285911 7680996861593908603 8138559063642055844 3764726204289796140 12349751806417762475 11286054919025025667 3339335830212207476 16316737971031403358 6809773074011536180 5095454644433967939 4387489821922598431 9367022573166004178 14469337905759465181 10206051945196270573 1664363001154989975 3701313516219529746 190278594937755262 13143215984982792276 5081689467949659487 10520755073416081510 6587369129485816118 17394397650203314289 18242856265443428122 6153159920485149829 13154533419131608328 16643581255498356641 4348376960930028965 18405733060530732596 16848526969995932258 6940877824889661068 4222695113002637891 1638576613279175227 6502541910695256992 245
next_genome_id: 9700
next_species_id: 21
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21], [13, 6, 23]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 10], [1, 6, 12], [2, 6, 7], [3, 6, 13], [4, 5, 11]]
genomes:
  - id: 9600
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9601
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.356086153501131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8330882424554634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2783293446831612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.521694189197172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9602
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6507852381722854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1735842165404033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.414291162693853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9603
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18055924168378934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319633590357847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1084252620169703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.410567399787108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.513397654903532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8517082310598063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.007992884654262511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5649820658804074, enabled: true}
  - id: 9604
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06588755899844499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.336328341255651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.900590883304542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.502576776589446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9467474517466743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9605
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9421046380915952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.051632911760981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9596978557526388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1873000702233334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9606
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.751562588623332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.907182015735738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25367482462133906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2404348341602722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9607
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9804079882413685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1370069419057272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.143756226347506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.017110490582290718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9608
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9609
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6725552550910494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1055236824326853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5467287690991172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.099200876141852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8020066302418358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9220042589307919, enabled: true}
  - id: 9610
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.190345518454717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1030852948047762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1067457616203695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1484008387114044, enabled: true}
  - id: 9611
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9433738144366566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13263252519509539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9612
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7787526562040943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3958467071216816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.758800129794775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.345458874146628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.054664766032273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20444789476082106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.573180472338217, enabled: true}
  - id: 9613
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1556582920780012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.75845596532853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3370043211500593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9415454189777837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9614
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.313076205813152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4216001470656866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5340932575861428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.345458874146628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.413256762411954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7437629516591708, enabled: true}
  - id: 9615
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12561007892345044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.550746296238963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7607262929569593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9616
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5929243159842312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4789550334304645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19197011701530386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.92871965020632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.418622799078914, enabled: true}
  - id: 9617
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26331377820303703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.578922553716919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15914608404756725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7607262929569593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9618
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7323819546605104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6323206220812714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8942844178739187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7003258506789836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9619
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6672365718786479, enabled: true}
  - id: 9620
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7202500060452635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19355516810588688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5584365279249413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9621
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4220363567574221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4231380583111286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9802671017086166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9753573431477824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9622
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.10660603788649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4065414448335012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.502576776589446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9623
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8924320750755401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46743323122743446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.75845596532853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.099200876141852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.519939695851087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9624
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38964937685257317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11837931691720216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7499397328109207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06373527617677743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.944120900533098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9625
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319633590357847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9769985038059606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.074045097426503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3779100036949545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9626
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2416641210641677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9795529299024033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32362392392927153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2962825876759725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3404151369774152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6978133169048876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3558531939574287, enabled: true}
  - id: 9627
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3222775573240981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.444234124638855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.345458874146628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9628
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9629
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2735746081131465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6419433049040215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4706814161430659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2755822900102998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8771515360993464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9630
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6485115119904685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8418643840720474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6565368997962406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2745416552682132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9631
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9632
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1133163720533477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9633
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3095901714914844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9634
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.171605115628421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.008341881980798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20559101001652247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5025491097601376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9635
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3853727705811945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.852470710673951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.250955364042603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.122004234254489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6101232803446892, enabled: true}
  - id: 9636
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4555341760551548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.297419746235677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1004173913871624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.587991302770674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.223055581174221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4208551737087949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9637
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4408135398231136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.29409340063129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.048427374982391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9253559398775777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8771515360993464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9638
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2603966664247339, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9783372050852683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6686232131896135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8623794594869576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1484008387114044, enabled: true}
  - id: 9639
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6300851414495783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9640
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9804079882413685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9538680542858273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12779026327686135, enabled: true}
  - id: 9641
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2332456816494624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.131890936254582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1408673517930033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5087945136346237, enabled: true}
  - id: 9642
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48003853720454925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.907182015735738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7361581275294247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.158684539368812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2101761345601694, enabled: true}
  - id: 9643
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5938993291169203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5455698253594581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18751532526008052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9253559398775777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9644
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9337438036277961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38964937685257317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08116748408147012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.876400369266833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9645
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.550746296238963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0511949041140825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.718394410168828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08562803744320768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9067032521053968, enabled: true}
  - id: 9646
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2307858672374494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26331377820303703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1651648437315636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5584365279249413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9647
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1317430197370382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7338326340268309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9546118506911379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353786002561471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3779100036949545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2317154769038665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9648
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.263804420294714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9601481478581215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3779100036949545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.12297208360772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5735335613382149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9649
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.008341881980798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4126839055028568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9650
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44324057187202204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5377484770477059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8443861916868123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.458377872436752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.12297208360772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40188142472640265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.132387199153614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9651
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8780583349924214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7347135792867102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.328991068116969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0026067276991644794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.502576776589446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7720690657459488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6172313988404575, enabled: true}
  - id: 9652
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.214780820018229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8341688517802933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5346354888973206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007926265195113302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25367482462133906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9653
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9804079882413685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07922154539212467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.008341881980798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.941366817451988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8771515360993464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12779026327686135, enabled: true}
  - id: 9654
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26331377820303703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3645327045077678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.303606150693564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3203652596322446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0959201570714443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8923442062664662, enabled: true}
  - id: 9655
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6970875129892875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.907779416244675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5672389228143522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9656
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9382110982989338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319633590357847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.941059703862158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.929441553502304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3073308638441294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6023237196974196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9657
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0517051855294364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9795422549143296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3669233323848005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.75845596532853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.223055581174221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7948542200153818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02274504313472603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8873847592104029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9658
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38964937685257317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18751532526008052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.976114568944505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7317681691492215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9659
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8436453248999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503538659232487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.599832214060361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12779026327686135, enabled: true}
  - id: 9660
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.790006960118266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3853727705811945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4846248505858557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.566619515541715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7946866591726308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.421117070588926, enabled: true}
  - id: 9661
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7974731400238179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5088729060674507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07140034087096003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9662
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8292333110201386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9663
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2307858672374494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0563331617242349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19197011701530386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.032231894709934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5584365279249413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9664
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19197011701530386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5584365279249413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23307338436819147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8806155266302198, enabled: true}
  - id: 9665
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38964937685257317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18751532526008052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.939671077197774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19816478401432744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9666
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3603234504830906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7248110267692279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0474520910702894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8802003152374493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5128325914490447, enabled: true}
  - id: 9667
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3831955326336116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6411620888633874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4465236703346076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8870458188045167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.449873966773383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7607262929569593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5128325914490447, enabled: true}
  - id: 9668
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.053597624439437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12633930324490256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42509102383383346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9381310272411053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3630937576008937, enabled: true}
  - id: 9669
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.465029878422055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19622908217366977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.97850502058061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30845291514093154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9670
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8289020775390319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078749459887222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9671
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.099200876141852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9321074474729032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9672
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3802089916295373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8780583349924214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09179522298666143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.345458874146628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8623794594869576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1484008387114044, enabled: true}
  - id: 9673
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5591161053632798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06588755899844499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6381161242582105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.458377872436752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.12297208360772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9885893061125888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17283157453605968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9674
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319633590357847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8995177727459502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5517367793240678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30819098677862355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49312681102991507, enabled: true}
  - id: 9675
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9326243471853668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2248944919621612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.621695509214325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.223055581174221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5384602218656054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3431902331152754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183633336520117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6330277113248249, enabled: true}
  - id: 9676
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8534199284472817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6215201481110842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6381161242582105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36081385199620236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.601467859100918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9538680542858273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.12297208360772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8802003152374493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5974589384230351, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5128325914490447, enabled: true}
  - id: 9677
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2307858672374494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19197011701530386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.999184580704167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9678
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7644561339759872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06588755899844499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3853727705811945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.202903146011326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2538054205059073, enabled: true}
  - id: 9679
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4216001470656866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4830088201597135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8623794594869576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2993143917006975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9680
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3831955326336116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5428460000127555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26331377820303703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9922857999912846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.97850502058061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.923130552411562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7607262929569593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9681
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6768101795949604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.606582630729944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6381161242582105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8443861916868123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9596978557526388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46158228975633553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9682
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10711946118725191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38964937685257317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6359660109109736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.834475406926754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.573259896512575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.752120257720341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9683
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8213279941307134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9379978784737232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6541484449038584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.75845596532853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.389508872132331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9415454189777837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9684
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7638821665442572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8995177727459502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9685
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6912119363241374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2309838527765369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0557825026833982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9538680542858273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12779026327686135, enabled: true}
  - id: 9686
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9804079882413685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3779100036949545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8802003152374493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.007992884654262511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9687
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0036973600835424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.244718714984258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8787545816188261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38785497118510137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9688
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44016779629919967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1234176421743296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9538680542858273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44846663896021294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6738245784063384, enabled: true}
  - id: 9689
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.801404672958534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8443861916868123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.6650758057879465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.12297208360772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9885893061125888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7607262929569593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.522213084556467, enabled: true}
  - id: 9690
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2307858672374494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3853727705811945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08041316217630198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.823157849728381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9691
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37332133136662016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.967373673975575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9596978557526388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9253559398775777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5656479619743104, enabled: true}
  - id: 9692
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7729489501558275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6237300199400313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0225107772275757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.336328341255651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5408323842611145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8384634464959864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9693
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5035596144641377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319633590357847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9405050508952384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8738392897185516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05578439755674264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3095901714914844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579665730388965, enabled: true}
  - id: 9694
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.807291046805056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.007830317336735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8331917960236335, enabled: true}
  - id: 9695
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1159448165958166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20913483936621424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.750677297208718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.641667044409005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04734518652205133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9696
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9844296954845788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0428907367712164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.552623894106389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.118448719621732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9697
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6765856802273835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45488044306899555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8397194719866814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8393337883427737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3710174763760146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9698
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8780583349924214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36081385199620236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8443861916868123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.031567364238545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5474894652842264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41163855346962375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9579221323707265, enabled: true}
  - id: 9699
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8341688517802933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.935415141067347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
species:
  - id: 18
    best_fitness: 10
    last_improved: 67
    created: 66
    members: [9600, 9601, 9602, 9603, 9604, 9605, 9606, 9607, 9608, 9609, 9610, 9611, 9612, 9613, 9614, 9615, 9616, 9617, 9618, 9619, 9620, 9621, 9622, 9623, 9624, 9625, 9626, 9627, 9628, 9629, 9630, 9631, 9632, 9633, 9634, 9635, 9636, 9637, 9638, 9639, 9640, 9641, 9642, 9643, 9644, 9645, 9646, 9647, 9648, 9649, 9650, 9651, 9652, 9653, 9654, 9655, 9656, 9657, 9658, 9659, 9660, 9661, 9662, 9663, 9664, 9665, 9666, 9667, 9668, 9669, 9670, 9671, 9672, 9673, 9674, 9675, 9676, 9677, 9678, 9679, 9680, 9681, 9682, 9683, 9684, 9685, 9686, 9687, 9688, 9689, 9690, 9691, 9692, 9693, 9694, 9695, 9696, 9697, 9698, 9699]
    representative:
      id: 9526
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2615199057514238, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.508564766189452, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.632288761705953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9620702529264609, enabled: true}
champion:
  fitness: 10
  generation: 29
  genome:
    id: 2957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
  - [2, 2.8468067175749656, 0.03901930158695464, 0.28936645200230504, 0, 200, 1, 6, 10, 0]
  - [3, 2.8468067175749656, 0.04107781588389772, 0.295868127026397, 0, 300, 1, 6, 10, 0]
  - [4, 2.8468067175749656, 0.03933006421731058, 0.2897099088372028, 0, 400, 1, 6, 10, 0]
  - [5, 2.8468067175749656, 0.040987940238242856, 0.2961285582533468, 0, 500, 2, 6, 10, 0]
  - [6, 2.8468067175749656, 0.05134102998004509, 0.3049666674517791, 0, 600, 1, 6, 10, 0]
  - [7, 9.999938964013511, 0.2173143535638753, 1.1746969885647525, 0, 794, 2, 6, 10, 0]
  - [8, 9.999938964013511, 0.1351940029294952, 1.0277702269925781, 0, 800, 1, 6, 10, 0]
  - [9, 9.999938964013511, 0.13739737444828948, 1.0364233016950355, 0, 900, 1, 6, 10, 0]
  - [10, 9.999938964013511, 0.14468061438003715, 1.0526882136860676, 0, 1000, 1, 6, 10, 0]
  - [11, 9.999938964013511, 0.2244139525818159, 1.1437045248611306, 0, 1100, 2, 6, 10, 0]
  - [12, 9.999938964013511, 0.20816386335839915, 1.1768556439172366, 0, 1200, 1, 6, 10, 0]
  - [13, 9.999938964013511, 0.18876416939064244, 1.0922002102515418, 0, 1300, 1, 6, 10, 0]
  - [14, 9.999938964013511, 0.22051932232072843, 1.1724519513944835, 0, 1400, 1, 6, 10, 0]
  - [15, 9.999938964013511, 0.2945881761584521, 1.2827358201428534, 0, 1500, 1, 6, 10, 0]
  - [16, 9.999938964013511, 0.4196765296124753, 1.5842238982489425, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.999938964013511, 0.21057643590356828, 1.1868940687924514, 0, 1700, 1, 6, 10, 0]
  - [18, 9.999938964013511, 0.12740239946791848, 1.003000477388362, 0, 1800, 1, 6, 10, 0]
  - [19, 9.999938964013511, 0.16480748321731184, 1.0584601860218563, 0, 1900, 1, 6, 10, 0]
  - [20, 9.999938964013511, 0.2096725616925569, 1.234866098058693, 0, 2000, 1, 6, 10, 0]
  - [21, 9.999938964013511, 0.18251852264578175, 1.0243896625399194, 0, 2100, 1, 6, 10, 0]
  - [22, 9.999938964013511, 0.2188767721142298, 1.1245774915980222, 0, 2200, 1, 6, 10, 0]
  - [23, 9.999938964013511, 0.3040448546841992, 1.213053505949258, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 9.999938964013511, 0.2758629564278993, 1.2625460824826726, 0, 2400, 2, 6, 10, 0]
  - [25, 9.999938964013511, 0.35871839976675846, 1.589303989564794, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 9.999938964013511, 0.33501837238868937, 1.379940045704262, 0, 2600, 1, 6, 10, 0]
  - [27, 9.999938964013511, 0.40973805440523514, 1.5575370908962274, 0, 2700, 1, 6, 10, 0]
  - [28, 9.999938964013511, 0.33963271821661833, 1.2968284137167663, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.28117658091923414, 1.422943095154963, 0, 2957, 1, 6, 10, 0]
  - [30, 10, 0.5115817990670876, 1.5691858499515081, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.4386364368885504, 1.7241429333500946, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.39790322955358776, 1.3183820051349815, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6920644375747298, 1.7315285548545485, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.6111616650653383, 1.8698941477182187, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.4999212691187088, 1.4561875913953375, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.7775712862071376, 1.8660498995373715, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7644281982055797, 1.9745415823105117, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.4209085302664747, 1.3865270137305832, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.4205819880382636, 1.3047949636485532, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.3872471996741514, 1.2886906262973443, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.6439262938803257, 1.5520680311091277, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8412623088151728, 2.16464573052321, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.6515215422754312, 1.7847763931045475, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.6741015844304736, 1.717113392207628, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1858538937095389, 2.3801000109184622, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.6195789151163748, 1.6302824878767053, 0, 4600, 1, 6, 10.02, 0.02]
  - [47, 10, 0.8283070001495031, 2.03819276603855, 0, 4700, 1, 6, 9.96, 0.01]
  - [48, 10, 0.9879994692522106, 2.122701071197295, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.7945423042067326, 1.868376586617659, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.5646197456798108, 1.553597193683771, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7293892731404619, 1.8331849344157143, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.895813766511575, 2.1855315368564714, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7548480604028863, 1.9865488540643534, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8276927583617778, 2.0721855416569976, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 0.6911129471881289, 2.001537317832303, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.9159648677922074, 2.0609589291738026, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 0.7161203645285487, 1.8295920827654109, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 0.7082539591264798, 1.9058759453370562, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 0.8872612816863515, 2.162133120301925, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.703359687670504, 1.5468144869044533, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 0.553070931714258, 1.525497444005438, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 0.5201823316784565, 1.5101467089167127, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 0.6370109574271742, 1.6175922533465819, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 0.8742256355299506, 1.9369242595312404, 0, 6400, 4, 6, 10, 0]
  - [65, 10, 0.8849363787945986, 1.79228204488746, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 1.0560102943374545, 1.9356700574215868, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 0.9029091144956815, 1.9005334529256306, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 1.5141767137727271, 2.878468737345661, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.3405010432707218, 2.784247407399142, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.2221724415833628, 2.476898586357797, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.8926395397712157, 2.9162657397354943, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.3537175295503445, 2.458063519312521, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 0.8461930705026159, 1.92724710199615, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.4687766706800767, 2.7011071157379467, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.5161835448687828, 2.80452514069683, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 0.9944168757996675, 2.374524769732448, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 1.0629371445162554, 2.275579673188291, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.4230894192109504, 2.763690357495699, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.9982512397429147, 2.2261153638095923, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 1.1404793622990579, 2.273832680189632, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 1.1591637428466868, 2.153803737273206, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.9115479468900355, 2.245554501381592, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 10, 0.8157068971779401, 1.7653261849203803, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.2604969266931922, 2.374029926266994, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.3970321486198174, 2.569717940070755, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.3715286106146605, 2.746990748782484, 0, 8600, 1, 6, 10.02, 0.02]
  - [87, 10, 1.0116560788667959, 2.03395729755959, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.036295525579587, 2.260310536612638, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 1.4893743404387054, 2.537548745030778, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.471905758012018, 2.5180284073931074, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.2229631325734898, 2.495899119016886, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.3838619162024526, 2.388933252554216, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.29258452680054, 2.5776646412239135, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 1.2456489832698008, 2.4677484417708686, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.8292731260781714, 1.836684991552276, 0, 9500, 1, 6, 10, 0]
# checksum fnv1a64 7e4481fca567e5fc
